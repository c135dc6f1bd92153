#include "engine/farm/scheduler.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace orowan::engine {

Scheduler::Scheduler(const RunPlan& plan, std::vector<RunStatus> status)
    : plan_(plan), status_(std::move(status)), order_(plan.runs.size()) {
  if (status_.size() != plan.runs.size()) {
    throw std::logic_error("Scheduler: one status per planned run expected");
  }
  for (RunStatus& s : status_) {
    if (s == RunStatus::running) s = RunStatus::pending;
  }
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  // Relaxations before shear runs, then longest first; ties keep plan order (deterministic).
  std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    const PlannedRun& ra = plan.runs[a];
    const PlannedRun& rb = plan.runs[b];
    if (ra.kind != rb.kind) return ra.kind == RunKind::relaxation;
    return ra.estimated_cost > rb.estimated_cost;
  });
}

std::optional<std::size_t> Scheduler::next() {
  for (const std::size_t run : order_) {
    if (status_[run] != RunStatus::pending) continue;
    const PlannedRun& planned = plan_.runs[run];
    if (planned.kind == RunKind::shear && status_[planned.relaxation_index] != RunStatus::done) {
      continue;
    }
    status_[run] = RunStatus::running;
    return run;
  }
  return std::nullopt;
}

std::vector<std::size_t> Scheduler::finish(std::size_t run, bool succeeded) {
  status_.at(run) = succeeded ? RunStatus::done : RunStatus::failed;
  return fail_orphans();
}

void Scheduler::release(std::size_t run) {
  status_.at(run) = RunStatus::pending;
}

std::vector<std::size_t> Scheduler::fail_orphans() {
  std::vector<std::size_t> failed;
  for (std::size_t run = plan_.relaxation_count; run < plan_.runs.size(); ++run) {
    if (status_[run] != RunStatus::pending) continue;
    if (status_[plan_.runs[run].relaxation_index] == RunStatus::failed) {
      status_[run] = RunStatus::failed;
      failed.push_back(run);
    }
  }
  return failed;
}

RunCounts Scheduler::counts() const {
  RunCounts counts;
  for (const RunStatus s : status_) {
    switch (s) {
      case RunStatus::pending:
        ++counts.pending;
        break;
      case RunStatus::running:
        ++counts.running;
        break;
      case RunStatus::done:
        ++counts.done;
        break;
      case RunStatus::failed:
        ++counts.failed;
        break;
    }
  }
  return counts;
}

bool Scheduler::complete() const {
  const RunCounts c = counts();
  return c.pending == 0 && c.running == 0;
}

}  // namespace orowan::engine
