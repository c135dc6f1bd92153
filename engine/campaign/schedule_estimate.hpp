#pragma once
// How long a plan takes on a number of worker cores, from the cost model.
//
// Replays what the master does (engine/farm/master.cpp): relaxations first, a shear run only
// once its relaxation is done, and among the runs that may start the longest expected one
// first (list scheduling; its makespan is at most total / workers + the longest chain of a
// relaxation and one of its shear runs).

#include <cstddef>

#include "engine/campaign/run_plan.hpp"

namespace orowan::engine {

struct ScheduleEstimate {
  int workers = 0;
  double makespan = 0.0;           // wall seconds until the last run ends
  double busy_core_seconds = 0.0;  // sum of the runs' estimated costs
  double critical_path = 0.0;      // longest relaxation + shear chain [s]: no core count beats it
  std::size_t longest_run = 0;     // plan index of the most expensive run
  // Busy share of the workers' time, busy_core_seconds / (workers * makespan).
  double efficiency() const {
    return makespan > 0.0 ? busy_core_seconds / (workers * makespan) : 1.0;
  }
};

// Uses each run's estimated_cost; `workers` >= 1.
ScheduleEstimate estimate_schedule(const RunPlan& plan, int workers);

}  // namespace orowan::engine
