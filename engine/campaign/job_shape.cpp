#include "engine/campaign/job_shape.hpp"

#include <cmath>
#include <stdexcept>

namespace orowan::engine {

JobShape suggest_job_shape(const RunPlan& plan, int cores, double walltime, double stop_margin) {
  if (!(walltime > stop_margin && stop_margin >= 0.0)) {
    throw std::invalid_argument("suggest_job_shape: need walltime > stop_margin >= 0");
  }
  JobShape shape;
  shape.cores = cores;
  shape.ranks = cores + 1;
  shape.walltime = walltime;
  shape.stop_margin = stop_margin;
  shape.schedule = estimate_schedule(plan, cores);
  const double computing_per_job = walltime - stop_margin;
  shape.jobs =
      std::max(1, static_cast<int>(std::ceil(shape.schedule.makespan / computing_per_job)));
  shape.requeues = shape.jobs - 1;
  shape.compute_core_hours = shape.schedule.busy_core_seconds / 3600.0;
  // Every job but the last runs to its warning and then checkpoints and exits within the
  // margin; the last ends with the campaign.
  const double elapsed = shape.schedule.makespan + shape.requeues * stop_margin;
  shape.allocated_core_hours = cores * elapsed / 3600.0;
  return shape;
}

}  // namespace orowan::engine
