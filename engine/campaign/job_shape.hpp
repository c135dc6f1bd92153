#pragma once
// The shape of the batch jobs that carry a campaign through a cluster's time limit
// (slurm/README.md).
//
// A job on C cores runs `mpirun -np C+1`: rank 0 is the master, which sleeps between polls
// (< 2% of a core), so C workers keep every allocated core computing. At the time-limit
// warning (`--signal=B:USR1@stop_margin`) every worker checkpoints at its next step and the
// job exits and requeues itself; the next job continues those runs from their checkpoints, so
// no work is lost and the campaign's wall time is the scheduled makespan on C workers, cut
// into jobs of (walltime - stop_margin) of computing each.

#include "engine/campaign/schedule_estimate.hpp"

namespace orowan::engine {

struct JobShape {
  int cores = 0;                      // C cores per job (one worker each)
  int ranks = 0;                      // C + 1 MPI ranks
  double walltime = 0.0;              // time limit of one job [s]
  double stop_margin = 0.0;           // time kept for checkpoint-and-exit at the warning [s]
  ScheduleEstimate schedule;          // on C workers
  int jobs = 0;                       // batch jobs in all (first submission + requeues)
  int requeues = 0;                   // jobs - 1
  double compute_core_hours = 0.0;    // cost model: sum over runs
  double allocated_core_hours = 0.0;  // C cores x the jobs' elapsed time, idle tail included
};

// walltime > stop_margin >= 0 [s]; cores >= 1.
JobShape suggest_job_shape(const RunPlan& plan, int cores, double walltime, double stop_margin);

}  // namespace orowan::engine
