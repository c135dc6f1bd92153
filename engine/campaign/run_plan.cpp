// The plan: relaxations first, then the shear runs grouped by the relaxation they start from.
// Runs are sorted by their parameters (sizes by N_x, then N_y), so the plan, like the run ids,
// does not depend on the order in which the file lists the values or the grids.

#include "engine/campaign/run_plan.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "engine/campaign/cost_model.hpp"
#include "engine/campaign/run_identity.hpp"
#include "engine/campaign/run_timing.hpp"

namespace orowan::engine {
namespace {}  // namespace

RunPlan plan_runs(const Campaign& campaign) {
  // Every shear run of every grid, each once, ordered by its relaxation's (size, alpha, e,
  // time step: largest first), then shear rate, then mu_p.
  struct ShearPoint {
    std::array<int, 2> size;
    double alpha, restitution, shear_rate, friction;
  };
  std::vector<ShearPoint> points;
  for (const Grid& grid : campaign.grids) {
    for (const auto& size : grid.sizes)
      for (const double alpha : grid.alpha)
        for (const double restitution : grid.restitution)
          for (const double shear_rate : grid.shear_rate)
            for (const double friction : grid.friction)
              points.push_back({size, alpha, restitution, shear_rate, friction});
  }

  RunPlan plan;
  std::map<std::string, std::size_t> relaxation_of_id;  // relaxation id -> plan index
  struct Pending {
    PlannedRun run;
    std::array<int, 2> size;
    double alpha, restitution, negative_time_step;
  };
  std::vector<Pending> relaxations;
  std::vector<std::pair<std::string, PlannedRun>> shear_runs;  // (relaxation id, run)
  std::set<std::string> shear_ids;
  for (const ShearPoint& point : points) {
    kernel::Scene scene;
    scene.material = campaign.material;
    scene.shape = {point.size[0], point.size[1], point.alpha};
    scene.restitution = point.restitution;
    const RunTiming timing = run_timing(campaign, scene, point.friction);
    scene.time_step = timing.time_step;
    const Protocol& protocol = timing.protocol;

    const std::string relaxation = relaxation_id(scene, protocol);
    if (!relaxation_of_id.contains(relaxation)) {
      relaxation_of_id[relaxation] = 0;
      PlannedRun run;
      run.kind = RunKind::relaxation;
      run.scene = scene;
      run.shear = {.shear_rate = 0.0, .friction = 0.0};
      run.steps = protocol.relaxation_steps;
      run.record_interval = protocol.record_interval;
      run.checkpoint_interval = protocol.checkpoint_interval;
      run.id = relaxation;
      run.estimated_cost = estimated_core_seconds(run);
      relaxations.push_back({run, point.size, point.alpha, point.restitution, -timing.time_step});
    }
    PlannedRun run;
    run.kind = RunKind::shear;
    run.scene = scene;
    run.shear = {.shear_rate = point.shear_rate, .friction = point.friction};
    run.steps = protocol.shear_steps;
    run.record_interval = protocol.record_interval;
    run.checkpoint_interval = protocol.checkpoint_interval;
    run.adaptive_stop = protocol.adaptive_stop;
    run.snapshot_interval = protocol.snapshot_interval.value_or(0);
    run.id = shear_id(run.scene, run.shear, protocol);
    run.estimated_cost = estimated_core_seconds(run);
    if (shear_ids.insert(run.id).second) shear_runs.emplace_back(relaxation, run);
  }

  std::sort(relaxations.begin(), relaxations.end(), [](const Pending& a, const Pending& b) {
    return std::tie(a.size, a.alpha, a.restitution, a.negative_time_step) <
           std::tie(b.size, b.alpha, b.restitution, b.negative_time_step);
  });
  for (Pending& pending : relaxations) {
    pending.run.relaxation_index = plan.runs.size();
    relaxation_of_id[pending.run.id] = plan.runs.size();
    plan.runs.push_back(pending.run);
  }
  plan.relaxation_count = plan.runs.size();
  for (auto& [relaxation, run] : shear_runs) run.relaxation_index = relaxation_of_id.at(relaxation);
  std::stable_sort(shear_runs.begin(), shear_runs.end(), [](const auto& a, const auto& b) {
    const PlannedRun& x = a.second;
    const PlannedRun& y = b.second;
    return std::tie(x.relaxation_index, x.shear.shear_rate, x.shear.friction) <
           std::tie(y.relaxation_index, y.shear.shear_rate, y.shear.friction);
  });
  for (auto& entry : shear_runs) plan.runs.push_back(std::move(entry.second));

  // Runs that several grids share were joined above, so ids are distinct unless two
  // different runs hash alike, which would be a bug here.
  std::set<std::string> ids;
  for (const PlannedRun& run : plan.runs) {
    if (!ids.insert(run.id).second) throw std::logic_error("plan_runs: duplicate run id " + run.id);
  }
  return plan;
}

}  // namespace orowan::engine
