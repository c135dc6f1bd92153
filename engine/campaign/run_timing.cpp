#include "engine/campaign/run_timing.hpp"

#include <algorithm>
#include <cmath>

#include "kernel/stability.hpp"

namespace orowan::engine {

double target_time_step(const Campaign& campaign, const kernel::Scene& scene, double friction) {
  const TimeStep& time_step = campaign.time_step;
  if (time_step.policy == TimeStepPolicy::fixed) return time_step.max;
  const double alpha = scene.shape.alpha;
  double target = std::min(
      time_step.max, time_step.safety * kernel::max_stable_time_step(campaign.material, alpha));
  if (friction > 0.0) {
    target = std::min(target, time_step.safety * kernel::max_stable_spin_time_step(
                                                     campaign.material, alpha, scene.restitution));
  }
  return target;
}

RunTiming run_timing(const Campaign& campaign, const kernel::Scene& scene, double friction) {
  const double max = campaign.time_step.max;
  const double target = target_time_step(campaign, scene, friction);
  RunTiming timing{.time_step = max, .protocol = campaign.protocol};
  if (target >= max) return timing;

  const Protocol& written = campaign.protocol;
  const long record_interval =
      static_cast<long>(std::ceil(static_cast<double>(written.record_interval) * max / target));
  const double factor =
      static_cast<double>(record_interval) / static_cast<double>(written.record_interval);
  const auto scaled = [factor](long steps) {
    return std::max(1L, std::lround(static_cast<double>(steps) * factor));
  };
  Protocol& protocol = timing.protocol;
  protocol.record_interval = record_interval;
  protocol.relaxation_steps = scaled(written.relaxation_steps);
  protocol.shear_steps = scaled(written.shear_steps);
  protocol.checkpoint_interval = scaled(written.checkpoint_interval);
  if (protocol.adaptive_stop) {
    protocol.adaptive_stop->check_interval =
        written.adaptive_stop->check_interval / written.record_interval * record_interval;
  }
  if (protocol.snapshot_interval) {
    protocol.snapshot_interval =
        *written.snapshot_interval / written.record_interval * record_interval;
  }
  timing.time_step =
      max * static_cast<double>(written.record_interval) / static_cast<double>(record_interval);
  return timing;
}

}  // namespace orowan::engine
