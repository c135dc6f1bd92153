#include "app/campaign_timing.hpp"

#include <algorithm>
#include <cmath>

namespace orowan::app {

const char* eta_basis_name(EtaBasis basis) {
  switch (basis) {
    case EtaBasis::measured:
      return "measured throughput";
    case EtaBasis::cost_model:
      return "cost model";
    case EtaBasis::none_left:
      return "every run has ended";
    case EtaBasis::unknown:
      return "unknown";
  }
  return "unknown";
}

std::optional<std::time_t> parse_utc(const std::string& text) {
  std::tm utc{};
  const char* end = strptime(text.c_str(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  if (end == nullptr || *end != '\0') return std::nullopt;
  return timegm(&utc);
}

std::string format_utc(std::time_t time) {
  std::tm utc{};
  gmtime_r(&time, &utc);
  char text[32] = {};
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

CampaignTiming campaign_timing(const StoreRuns& runs, bool campaign_running,
                               std::optional<std::time_t> job_start, std::time_t now) {
  CampaignTiming timing;
  if (campaign_running) timing.job_start = job_start;
  std::size_t running = 0;
  double ended_estimate = 0.0, ended_wall_seconds = 0.0;
  for (std::size_t row = 0; row < runs.size(); ++row) {
    const double estimate = runs.estimated_core_seconds[row];
    if (!runs.ended(row)) {
      ++timing.remaining_runs;
      timing.remaining_particle_steps += runs.remaining_particle_steps(row);
      // The cost model's estimate is for the whole run; what is left of it goes with the steps.
      const double left = runs.steps[row] > 0 ? runs.remaining_particle_steps(row) /
                                                    runs.planned_particle_steps(row)
                                              : 0.0;
      timing.remaining_core_seconds += estimate * left;
      if (runs.records[row].status == engine::RunStatus::running) {
        ++running;
        timing.job_core_seconds += estimate * (1.0 - left);  // to its last checkpoint
      }
      continue;
    }
    const std::optional<std::time_t> finished = parse_utc(runs.provenance[row].finished_utc);
    if (!finished) continue;  // e.g. a shear run failed with its relaxation, never computed
    const double wall_seconds = runs.provenance[row].wall_seconds;
    ended_estimate += estimate;
    ended_wall_seconds += wall_seconds;
    if (timing.job_start && *finished >= *timing.job_start) {
      // a resumed run: only the part of its compute time that falls into this job
      const double in_job = static_cast<double>(*finished - *timing.job_start);
      timing.job_core_seconds +=
          estimate * (wall_seconds > in_job ? std::max(in_job, 0.0) / wall_seconds : 1.0);
    }
    ++timing.ended_runs;
    timing.ended_particle_steps += static_cast<double>(runs.particles[row]) *
                                   static_cast<double>(runs.records[row].steps_done);
    const auto started = static_cast<std::time_t>(
        std::floor(static_cast<double>(*finished) - runs.provenance[row].wall_seconds));
    timing.first_start = std::min(timing.first_start.value_or(started), started);
    timing.last_finish = std::max(timing.last_finish.value_or(*finished), *finished);
  }
  if (timing.first_start) {
    timing.until_now = campaign_running;
    const std::time_t end =
        campaign_running ? std::max(now, *timing.last_finish) : *timing.last_finish;
    timing.elapsed_seconds = static_cast<double>(end - *timing.first_start);
  }
  if (timing.ended_runs > 0 && timing.elapsed_seconds > 0.0) {
    timing.runs_per_hour = static_cast<double>(timing.ended_runs) * 3600.0 / timing.elapsed_seconds;
    timing.particle_steps_per_second = timing.ended_particle_steps / timing.elapsed_seconds;
  }
  if (ended_estimate > 0.0 && ended_wall_seconds > 0.0)
    timing.cost_model_slowness = ended_wall_seconds / ended_estimate;
  const double job_seconds = timing.job_start ? static_cast<double>(now - *timing.job_start) : 0.0;
  if (timing.remaining_runs == 0) {
    timing.basis = EtaBasis::none_left;
  } else if (!campaign_running) {
    timing.basis = EtaBasis::unknown;
  } else if (timing.job_core_seconds > 0.0 && job_seconds > 0.0) {
    timing.basis = EtaBasis::measured;
    timing.eta_seconds = timing.remaining_core_seconds * job_seconds / timing.job_core_seconds;
  } else if (running > 0) {
    timing.basis = EtaBasis::cost_model;
    timing.eta_seconds = timing.remaining_core_seconds / static_cast<double>(running);
  }
  return timing;
}

}  // namespace orowan::app
