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
namespace {

// One shear run of a grid: a point of the product of its lists.
struct ShearPoint {
  std::array<int, 2> size;
  double alpha, restitution, shear_rate, friction;
};

// Every shear run of every grid (those that several grids share more than once).
std::vector<ShearPoint> shear_points(const Campaign& campaign) {
  std::vector<ShearPoint> points;
  for (const Grid& grid : campaign.grids) {
    for (const auto& size : grid.sizes)
      for (const double alpha : grid.alpha)
        for (const double restitution : grid.restitution)
          for (const double shear_rate : grid.shear_rate)
            for (const double friction : grid.friction)
              points.push_back({size, alpha, restitution, shear_rate, friction});
  }
  return points;
}

// The relaxation a shear run starts from, at that run's time step and scaled protocol.
PlannedRun relaxation_run(const kernel::Scene& scene, const Protocol& protocol) {
  PlannedRun run;
  run.kind = RunKind::relaxation;
  run.scene = scene;
  run.shear = {.shear_rate = 0.0, .friction = 0.0};
  run.steps = protocol.relaxation_steps;
  run.record_interval = protocol.record_interval;
  run.checkpoint_interval = protocol.checkpoint_interval;
  run.id = relaxation_id(scene, protocol);
  run.estimated_cost = estimated_core_seconds(run);
  return run;
}

PlannedRun shear_run(const kernel::Scene& scene, const ShearPoint& point,
                     const Protocol& protocol) {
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
  return run;
}

// A relaxation with what it is ordered by: (size, alpha, e, time step: largest first).
struct PendingRelaxation {
  PlannedRun run;
  std::array<int, 2> size;
  double alpha, restitution, negative_time_step;
};

// The runs of the campaign, each once, before they are ordered.
struct UnorderedRuns {
  std::vector<PendingRelaxation> relaxations;
  std::vector<std::pair<std::string, PlannedRun>> shear_runs;  // (relaxation id, run)
};

UnorderedRuns collect_runs(const Campaign& campaign) {
  UnorderedRuns runs;
  std::set<std::string> relaxation_ids, shear_ids;
  for (const ShearPoint& point : shear_points(campaign)) {
    kernel::Scene scene;
    scene.material = campaign.material;
    scene.shape = {point.size[0], point.size[1], point.alpha};
    scene.restitution = point.restitution;
    const RunTiming timing = run_timing(campaign, scene, point.friction);
    scene.time_step = timing.time_step;
    const Protocol& protocol = timing.protocol;

    PlannedRun relaxation = relaxation_run(scene, protocol);
    const std::string starts_from = relaxation.id;
    if (relaxation_ids.insert(starts_from).second) {
      runs.relaxations.push_back(
          {std::move(relaxation), point.size, point.alpha, point.restitution, -timing.time_step});
    }
    PlannedRun run = shear_run(scene, point, protocol);
    if (shear_ids.insert(run.id).second) runs.shear_runs.emplace_back(starts_from, run);
  }
  return runs;
}

// Relaxations first, by (size, alpha, e, time step: largest first); then the shear runs by
// their relaxation, shear rate and mu_p, each pointing at its relaxation.
RunPlan ordered_plan(UnorderedRuns runs) {
  RunPlan plan;
  std::sort(runs.relaxations.begin(), runs.relaxations.end(),
            [](const PendingRelaxation& a, const PendingRelaxation& b) {
              return std::tie(a.size, a.alpha, a.restitution, a.negative_time_step) <
                     std::tie(b.size, b.alpha, b.restitution, b.negative_time_step);
            });
  std::map<std::string, std::size_t> relaxation_of_id;  // relaxation id -> plan index
  for (PendingRelaxation& pending : runs.relaxations) {
    pending.run.relaxation_index = plan.runs.size();
    relaxation_of_id[pending.run.id] = plan.runs.size();
    plan.runs.push_back(pending.run);
  }
  plan.relaxation_count = plan.runs.size();
  for (auto& [relaxation, run] : runs.shear_runs)
    run.relaxation_index = relaxation_of_id.at(relaxation);
  std::stable_sort(runs.shear_runs.begin(), runs.shear_runs.end(),
                   [](const auto& a, const auto& b) {
                     const PlannedRun& x = a.second;
                     const PlannedRun& y = b.second;
                     return std::tie(x.relaxation_index, x.shear.shear_rate, x.shear.friction) <
                            std::tie(y.relaxation_index, y.shear.shear_rate, y.shear.friction);
                   });
  for (auto& entry : runs.shear_runs) plan.runs.push_back(std::move(entry.second));
  return plan;
}

// Runs that several grids share were joined, so ids are distinct unless two different runs
// hash alike, which would be a bug here.
void check_distinct_ids(const RunPlan& plan) {
  std::set<std::string> ids;
  for (const PlannedRun& run : plan.runs) {
    if (!ids.insert(run.id).second) throw std::logic_error("plan_runs: duplicate run id " + run.id);
  }
}

}  // namespace

RunPlan plan_runs(const Campaign& campaign) {
  RunPlan plan = ordered_plan(collect_runs(campaign));
  check_distinct_ids(plan);
  return plan;
}

}  // namespace orowan::engine
