#include "engine/campaign/schedule_estimate.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace orowan::engine {

ScheduleEstimate estimate_schedule(const RunPlan& plan, int workers) {
  if (workers < 1) throw std::invalid_argument("estimate_schedule: workers must be >= 1");
  ScheduleEstimate estimate;
  estimate.workers = workers;

  std::vector<std::vector<std::size_t>> shear_of(plan.relaxation_count);
  std::vector<double> longest_shear(plan.relaxation_count, 0.0);
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlannedRun& run = plan.runs[i];
    estimate.busy_core_seconds += run.estimated_cost;
    if (run.estimated_cost > plan.runs[estimate.longest_run].estimated_cost) {
      estimate.longest_run = i;
    }
    if (run.kind == RunKind::shear) {
      shear_of[run.relaxation_index].push_back(i);
      longest_shear[run.relaxation_index] =
          std::max(longest_shear[run.relaxation_index], run.estimated_cost);
    }
  }
  for (std::size_t r = 0; r < plan.relaxation_count; ++r) {
    estimate.critical_path =
        std::max(estimate.critical_path, plan.runs[r].estimated_cost + longest_shear[r]);
  }

  // Ready runs: relaxations before shear runs, then the longest first, then plan order.
  const auto later = [&plan](std::size_t a, std::size_t b) {
    const auto key = [&plan](std::size_t i) {
      return std::make_tuple(plan.runs[i].kind == RunKind::shear, -plan.runs[i].estimated_cost, i);
    };
    return key(a) > key(b);
  };
  std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(later)> ready(later);
  for (std::size_t r = 0; r < plan.relaxation_count; ++r) ready.push(r);

  using Finish = std::pair<double, std::size_t>;  // (time, run)
  std::priority_queue<Finish, std::vector<Finish>, std::greater<>> running;
  int idle = workers;
  double now = 0.0;
  for (;;) {
    while (idle > 0 && !ready.empty()) {
      const std::size_t run = ready.top();
      ready.pop();
      running.emplace(now + plan.runs[run].estimated_cost, run);
      --idle;
    }
    if (running.empty()) break;
    const auto [time, run] = running.top();
    running.pop();
    now = time;
    ++idle;
    if (plan.runs[run].kind == RunKind::relaxation) {
      for (const std::size_t shear : shear_of[run]) ready.push(shear);
    }
  }
  estimate.makespan = now;
  return estimate;
}

}  // namespace orowan::engine
