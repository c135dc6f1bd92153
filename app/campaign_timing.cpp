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

CampaignTiming campaign_timing(const StoreRuns& runs, bool campaign_running, std::time_t now) {
  CampaignTiming timing;
  std::size_t running = 0;
  for (std::size_t row = 0; row < runs.size(); ++row) {
    if (runs.records[row].status == engine::RunStatus::running) ++running;
    if (!runs.ended(row)) {
      ++timing.remaining_runs;
      timing.remaining_particle_steps += runs.remaining_particle_steps(row);
      // The cost model's estimate is for the whole run; what is left of it goes with the steps.
      const double left = runs.steps[row] > 0 ? runs.remaining_particle_steps(row) /
                                                    runs.planned_particle_steps(row)
                                              : 0.0;
      timing.remaining_core_seconds += runs.estimated_core_seconds[row] * left;
      continue;
    }
    const std::optional<std::time_t> finished = parse_utc(runs.provenance[row].finished_utc);
    if (!finished) continue;  // e.g. a shear run failed with its relaxation, never computed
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
  if (timing.remaining_runs == 0) {
    timing.basis = EtaBasis::none_left;
  } else if (timing.particle_steps_per_second && *timing.particle_steps_per_second > 0.0) {
    timing.basis = EtaBasis::measured;
    timing.eta_seconds = timing.remaining_particle_steps / *timing.particle_steps_per_second;
  } else if (campaign_running && running > 0) {
    timing.basis = EtaBasis::cost_model;
    timing.eta_seconds = timing.remaining_core_seconds / static_cast<double>(running);
  }
  return timing;
}

}  // namespace orowan::app
