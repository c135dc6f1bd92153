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
// steps_done) per second of elapsed time, i.e. of the whole campaign on all its workers. The
// ETA is the particle-steps still planned (for an adaptive campaign an upper bound: runs may
// stop early) over that throughput; before any run has ended it is the cost model's core-
// seconds still to go (engine/campaign/cost_model.hpp, stored per run in /provenance/runs
// estimated_core_seconds) over the runs in flight, one per busy worker.

#include <cstddef>
#include <ctime>
#include <optional>
#include <string>

#include "app/store_runs.hpp"

namespace orowan::app {

enum class EtaBasis {
  measured,    // remaining particle-steps / measured throughput
  cost_model,  // nothing ended yet: the cost model's remaining core-seconds / busy workers
  none_left,   // every run has ended
  unknown      // nothing ended and no campaign running: only the cost model's core-seconds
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
  EtaBasis basis = EtaBasis::unknown;
  std::optional<double> eta_seconds;
};

// "2026-12-04T10:15:30Z" as seconds since the epoch; nullopt if it is not that form.
std::optional<std::time_t> parse_utc(const std::string& text);
std::string format_utc(std::time_t time);

// The timing of every run of the store; `campaign_running`: a live campaign holds its lock.
CampaignTiming campaign_timing(const StoreRuns& runs, bool campaign_running, std::time_t now);

}  // namespace orowan::app
