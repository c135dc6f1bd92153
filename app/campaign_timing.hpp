#pragma once
// `status`'s timing line: how long the campaign has run, how fast it goes and when it ends.
//
// The run table holds, for every ended run, when it finished (finished_utc, to the second) and
// its compute time (wall_seconds, summed over every job that worked on it); it holds no start
// time. So the campaign's first start is estimated as the earliest (finished_utc -
// wall_seconds) of the ended runs: exact for a run computed in one go, earlier by the time a
// resumed run waited between jobs. The elapsed time runs from there to now while a campaign
// runs on the store, else to the last finish; it includes any time between batch jobs.
//
// Throughput is over the ended runs: runs per hour and particle-steps (particle_count x
// steps_done) per second of elapsed time, i.e. of the whole campaign on all its workers.
//
// The ETA comes from the running job alone, so that neither the time between batch jobs nor
// another machine's speed enters it. The work is counted in the cost model's core-seconds
// (engine/campaign/cost_model.hpp, stored per run in /provenance/runs estimated_core_seconds),
// which weighs a frictional particle-step 2.5 times a frictionless one: what is left is each
// unfinished run's estimate times its share of steps still to compute; what this job has done
// is the same share of the runs it has ended (the part of a resumed run's compute time spent
// in this job) and the checkpointed progress of its runs in flight. ETA = left / (done /
// time since the job started): the cost model calibrated by this job's own pace. Before the job
// has done anything measurable it is the cost model's core-seconds left over the runs in
// flight, one per busy worker. With no campaign running there is no ETA, only the core-seconds
// left, scaled by the speed the ended runs measured against the cost model.

#include <cstddef>
#include <ctime>
#include <optional>
#include <string>

#include "app/store_runs.hpp"

namespace orowan::app {

enum class EtaBasis {
  measured,    // remaining cost-model core-seconds / this job's measured pace
  cost_model,  // the job has done nothing measurable yet: remaining core-seconds / busy workers
  none_left,   // every run has ended
  unknown      // no campaign running: only the core-seconds left
};

const char* eta_basis_name(EtaBasis basis);

struct CampaignTiming {
  std::size_t ended_runs = 0;                           // with a finish time
  std::optional<std::time_t> first_start, last_finish;  // [s since the epoch]
  bool until_now = false;                               // elapsed runs to now, not last finish
  double elapsed_seconds = 0.0;
  double ended_particle_steps = 0.0;
  std::optional<double> runs_per_hour, particle_steps_per_second;
  std::size_t remaining_runs = 0;
  double remaining_particle_steps = 0.0;
  double remaining_core_seconds = 0.0;  // by the cost model
  // Compute time the ended runs took per core-second the cost model gave them (1: as fast as
  // the model; 2: half its speed); nullopt before any run has ended.
  std::optional<double> cost_model_slowness;
  std::optional<std::time_t> job_start;  // of the running job, when known
  double job_core_seconds = 0.0;         // cost-model core-seconds done by the running job
  EtaBasis basis = EtaBasis::unknown;
  std::optional<double> eta_seconds;
};

// "2026-12-04T10:15:30Z" as seconds since the epoch; nullopt if it is not that form.
std::optional<std::time_t> parse_utc(const std::string& text);
std::string format_utc(std::time_t time);

// The timing of every run of the store; `campaign_running`: a live campaign holds its lock,
// started at `job_start` (if known: on the lock holder's host).
CampaignTiming campaign_timing(const StoreRuns& runs, bool campaign_running,
                               std::optional<std::time_t> job_start, std::time_t now);

}  // namespace orowan::app
