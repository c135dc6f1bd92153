// `orowan status STORE`: counts of runs by state and the progress of every run.
//
// Reads the store serially without HDF5's file lock, so it works while a campaign writes the
// store (whose state columns are raw data written straight to the file) and after a crash. The
// lock file beside the store tells whether a campaign is running; a run the store shows
// `running` while no campaign runs was interrupted and resumes from its checkpoint.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/json_text.hpp"
#include "engine/store/lock_file.hpp"
#include "engine/store/store.hpp"
#include "hdf5/dataset.hpp"

namespace orowan::app {
namespace {

using engine::RunStatus;

struct StatusOptions {
  std::string store_path;
  bool summary_only = false;
  bool failed_only = false;
  bool json = false;
  std::vector<std::string> states;  // list only runs in these states (empty: all)
};

// A run's state as `status` names it: pending, running (or interrupted), converged (an
// adaptive run that stopped early), done, failed.
std::string state_of(const engine::RunRecord& record, bool campaign_running);

const char* status_name(RunStatus status, bool campaign_running) {
  switch (status) {
    case RunStatus::pending:
      return "pending";
    case RunStatus::running:
      return campaign_running ? "running" : "interrupted";
    case RunStatus::done:
      return "done";
    case RunStatus::failed:
      return "failed";
  }
  return "?";
}

std::string bar(double fraction, int width = 30) {
  const int filled = static_cast<int>(fraction * width + 0.5);
  return "[" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(width - filled), '.') + "]";
}

// Whether a campaign is running on the store, and the line that says so.
std::pair<bool, std::string> campaign_state(const std::string& store_path) {
  const std::string lock_path = store_path + ".lock";
  const std::optional<engine::LockHolder> holder = engine::read_lock_holder(lock_path);
  if (!holder) return {false, "not running"};
  if (engine::lock_holder_alive(*holder)) {
    return {true, fmt::format("running (pid {} on host {}, lock {})", holder->pid, holder->host,
                              lock_path)};
  }
  return {false, fmt::format("not running: the lock {} of pid {} on host {} is stale (that job "
                             "died); the next `orowan run` takes it over",
                             lock_path, holder->pid, holder->host)};
}

std::string state_of(const engine::RunRecord& record, bool campaign_running) {
  if (record.status == RunStatus::done && record.stop_reason == "converged") return "converged";
  return status_name(record.status, campaign_running);
}

// --state done also lists the converged runs (they are done, early).
bool listed(const StatusOptions& options, const std::string& state) {
  if (options.failed_only && state != "failed") return false;
  if (options.states.empty()) return true;
  for (const std::string& wanted : options.states)
    if (wanted == state || (wanted == "done" && state == "converged")) return true;
  return false;
}

int show_status(const StatusOptions& options) {
  const engine::Store store = engine::Store::open_serial(options.store_path);
  const hdf5::File& file = store.file();
  const auto column = [&](const char* name) { return std::string("/results/runs/") + name; };
  const std::vector<std::string> ids = store.runs().ids();
  const std::vector<engine::RunRecord> records = store.runs().records();
  const auto kind = hdf5::read_vector<std::int8_t>(file, column("kind"));
  const auto cells_x = hdf5::read_vector<std::int64_t>(file, column("N_x"));
  const auto rows = hdf5::read_vector<std::int64_t>(file, column("N_y"));
  const auto particles = hdf5::read_vector<std::int64_t>(file, column("particle_count"));
  const auto steps = hdf5::read_vector<std::int64_t>(file, column("steps"));
  const auto alpha = hdf5::read_vector<double>(file, column("alpha"));
  const auto restitution = hdf5::read_vector<double>(file, column("restitution"));
  const auto shear_rate = hdf5::read_vector<double>(file, column("shear_rate"));
  const auto friction = hdf5::read_vector<double>(file, column("friction"));
  const auto [running, campaign_line] = campaign_state(options.store_path);

  std::size_t counts[4] = {};
  double total = 0.0, finished = 0.0;
  for (std::size_t r = 0; r < records.size(); ++r) {
    ++counts[static_cast<int>(records[r].status)];
    const double work = static_cast<double>(particles[r]) * static_cast<double>(steps[r]);
    total += work;
    const bool ended =
        records[r].status == RunStatus::done || records[r].status == RunStatus::failed;
    finished +=
        ended ? work
              : static_cast<double>(particles[r]) * static_cast<double>(records[r].steps_done);
  }
  const double fraction = total > 0.0 ? finished / total : 0.0;

  // The validity verdict of the reduced runs, if `orowan reduce` has written /results/reduced.
  struct Verdict {
    bool valid = false;
    std::string reason;
  };
  std::map<std::int64_t, Verdict> verdicts;  // run row -> verdict
  if (hdf5::exists(file, "/results/reduced/numerically_valid")) {
    const auto run_row = hdf5::read_vector<std::int64_t>(file, "/results/reduced/run_row");
    const auto valid = hdf5::read_vector<std::int8_t>(file, "/results/reduced/numerically_valid");
    const std::vector<std::string> reasons =
        hdf5::Dataset::open(file, "/results/reduced/validity_reason").read_strings();
    for (std::size_t k = 0; k < run_row.size(); ++k)
      verdicts[run_row[k]] = {valid.at(k) != 0, reasons.at(k)};
  }
  if (options.json) {
    fmt::print("{{\n  \"store\": {},\n  \"campaign\": {},\n  \"campaign_hash\": {},\n",
               json_string(options.store_path), json_string(store.campaign_name()),
               json_string(store.campaign_hash()));
    fmt::print("  \"campaign_running\": {},\n  \"campaign_state\": {},\n",
               running ? "true" : "false", json_string(campaign_line));
    fmt::print(
        "  \"counts\": {{\"total\": {}, \"done\": {}, \"{}\": {}, \"pending\": {}, "
        "\"failed\": {}}},\n",
        records.size(), counts[2], running ? "running" : "interrupted", counts[1], counts[0],
        counts[3]);
    fmt::print("  \"particle_steps\": {},\n  \"progress\": {},\n", json_number(total),
               json_number(fraction));
    fmt::print("  \"runs\": [");
    bool first = true;
    for (std::size_t r = 0; r < records.size() && !options.summary_only; ++r) {
      const engine::RunRecord& record = records[r];
      const std::string state = state_of(record, running);
      if (!listed(options, state)) continue;
      const auto verdict = verdicts.find(static_cast<std::int64_t>(r));
      fmt::print(
          "{}\n    {{\"row\": {}, \"id\": {}, \"kind\": \"{}\", \"N_x\": {}, \"N_y\": {}, "
          "\"alpha\": {}, \"restitution\": {}, \"shear_rate\": {}, \"friction\": {}, "
          "\"state\": {}, \"steps_done\": {}, \"steps\": {}, \"numerically_valid\": {}, "
          "\"validity_reason\": {}, \"failure_reason\": {}}}",
          first ? "" : ",", r, json_string(ids[r]), kind[r] == 1 ? "shear" : "relaxation",
          cells_x[r], rows[r], json_number(alpha[r]), json_number(restitution[r]),
          json_number(shear_rate[r]), json_number(friction[r]), json_string(state),
          record.steps_done, steps[r],
          verdict == verdicts.end() ? "null" : (verdict->second.valid ? "true" : "false"),
          verdict == verdicts.end() ? "null" : json_string(verdict->second.reason),
          record.status == RunStatus::failed ? json_string(record.failure_reason) : "null");
      first = false;
    }
    fmt::print("{}]\n}}\n", first ? "" : "\n  ");
    return done;
  }
  fmt::print("store     {}\n", options.store_path);
  fmt::print("campaign  '{}' (hash {}), {}\n", store.campaign_name(), store.campaign_hash(),
             campaign_line);
  fmt::print("runs      {} total: {} done, {} {}, {} pending, {} failed\n", records.size(),
             counts[2], counts[1], running ? "running" : "interrupted", counts[0], counts[3]);
  fmt::print("progress  {} {:.1f}% of {:.3g} particle-steps\n", bar(fraction), 100.0 * fraction,
             total);
  if (!verdicts.empty()) {
    const auto valid = std::count_if(verdicts.begin(), verdicts.end(),
                                     [](const auto& entry) { return entry.second.valid; });
    fmt::print(
        "verdict   {} reduced shear runs: {} numerically valid, {} flagged (orowan reduce; "
        "docs/reduce.md)\n",
        verdicts.size(), valid, verdicts.size() - static_cast<std::size_t>(valid));
  }
  if (options.summary_only) return done;

  fmt::print(
      "\n{:>5}  {:16}  {:10}  {:>4} {:>4} {:>5} {:>4} {:>8} {:>7}  {:11}  {:>21} {:>6}  {}\n",
      "row", "id", "kind", "N_x", "N_y", "alpha", "e", "rate", "mu_p", "status", "steps", "%",
      verdicts.empty() ? "" : "valid");
  for (std::size_t r = 0; r < records.size(); ++r) {
    const engine::RunRecord& record = records[r];
    if (!listed(options, state_of(record, running))) continue;
    const bool shear = kind[r] == 1;
    const bool ended = record.status == RunStatus::done || record.status == RunStatus::failed;
    const double percent =
        ended && record.status == RunStatus::done
            ? 100.0
            : 100.0 * static_cast<double>(record.steps_done) / static_cast<double>(steps[r]);
    const auto verdict = verdicts.find(static_cast<std::int64_t>(r));
    const std::string valid_column =
        verdict == verdicts.end() ? "" : (verdict->second.valid ? "yes" : "NO");
    fmt::print(
        "{:>5}  {:16}  {:10}  {:>4} {:>4} {:>5} {:>4} {:>8} {:>7}  {:11}  {:>10}/{:<10} {:>6.1f}  "
        "{}\n",
        r, ids[r], shear ? "shear" : "relaxation", cells_x[r], rows[r], alpha[r], restitution[r],
        shear ? fmt::format("{:g}", shear_rate[r]) : "-",
        shear ? fmt::format("{:g}", friction[r]) : "-",
        // An adaptive run that stopped early is done; say why it has fewer steps.
        state_of(record, running), record.steps_done, steps[r], percent, valid_column);
    if (verdict != verdicts.end() && !verdict->second.valid) {
      fmt::print("       flagged: {}\n", verdict->second.reason);
    }
    if (record.status == RunStatus::failed) {
      fmt::print("       failed{}: {}\n",
                 record.failure_step >= 0 ? fmt::format(" at step {}", record.failure_step) : "",
                 record.failure_reason);
    }
  }
  return done;
}

}  // namespace

void add_status_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<StatusOptions>();
  CLI::App* command =
      app.add_subcommand("status",
                         "Counts of runs by state and per-run progress of a store (also while a "
                         "campaign runs on it, and after a crash)");
  command->add_option("store", options->store_path, "the campaign's HDF5 store")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_flag("--summary", options->summary_only, "only the counts, no per-run table");
  command->add_flag("--failed", options->failed_only, "list only the failed runs");
  command
      ->add_option("--state", options->states,
                   "list only runs in these states (repeatable): pending, running, interrupted, "
                   "done (includes converged), converged, failed")
      ->check(CLI::IsMember({"pending", "running", "interrupted", "done", "converged", "failed"}));
  command->add_flag("--json", options->json,
                    "print the counts and the runs as JSON on stdout (for scripts; --summary and "
                    "--state apply)");
  command->callback([options, &exit_code] {
    try {
      exit_code = show_status(*options);
    } catch (const engine::StoreError& error) {
      spdlog::error("{}", error.what());
      exit_code = bad_input;
    }
  });
}

}  // namespace orowan::app
