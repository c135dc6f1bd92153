// The plan: relaxations first, then the shear runs grouped by the relaxation they start from.
// Grid lists are taken in ascending order (sizes by N_x, then N_y), so the plan, like the run
// ids, does not depend on the order in which the file lists the values.

#include "engine/campaign/run_plan.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "engine/campaign/cost_model.hpp"
#include "engine/campaign/run_identity.hpp"

namespace orowan::engine {
namespace {

template <typename T>
std::vector<T> ascending(std::vector<T> values) {
  std::sort(values.begin(), values.end());
  return values;
}

}  // namespace

RunPlan plan_runs(const Campaign& campaign) {
  const Grid& grid = campaign.grid;
  const Protocol& protocol = campaign.protocol;
  RunPlan plan;

  for (const auto& size : ascending(grid.sizes)) {
    for (const double alpha : ascending(grid.alpha)) {
      for (const double restitution : ascending(grid.restitution)) {
        PlannedRun run;
        run.kind = RunKind::relaxation;
        run.scene.material = campaign.material;
        run.scene.shape = {size[0], size[1], alpha};
        run.scene.restitution = restitution;
        run.scene.time_step = campaign.time_step;
        run.shear = {.shear_rate = 0.0, .friction = 0.0};
        run.steps = protocol.relaxation_steps;
        run.record_interval = protocol.record_interval;
        run.checkpoint_interval = protocol.checkpoint_interval;
        run.relaxation_index = plan.runs.size();
        run.id = relaxation_id(run.scene, protocol);
        run.estimated_cost = estimated_core_seconds(run);
        plan.runs.push_back(run);
      }
    }
  }
  plan.relaxation_count = plan.runs.size();

  for (std::size_t relaxation = 0; relaxation < plan.relaxation_count; ++relaxation) {
    for (const double shear_rate : ascending(grid.shear_rate)) {
      for (const double friction : ascending(grid.friction)) {
        PlannedRun run;
        run.kind = RunKind::shear;
        run.scene = plan.runs[relaxation].scene;
        run.shear = {.shear_rate = shear_rate, .friction = friction};
        run.steps = protocol.shear_steps;
        run.record_interval = protocol.record_interval;
        run.checkpoint_interval = protocol.checkpoint_interval;
        run.adaptive_stop = protocol.adaptive_stop;
        run.relaxation_index = relaxation;
        run.id = shear_id(run.scene, run.shear, protocol);
        run.estimated_cost = estimated_core_seconds(run);
        plan.runs.push_back(run);
      }
    }
  }

  // The grid's lists hold distinct values (validated), so ids are distinct unless two runs
  // are the same run, which would be a bug here.
  std::set<std::string> ids;
  for (const PlannedRun& run : plan.runs) {
    if (!ids.insert(run.id).second) throw std::logic_error("plan_runs: duplicate run id " + run.id);
  }
  return plan;
}

}  // namespace orowan::engine
