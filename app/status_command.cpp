// `orowan status STORE`: where a campaign stands, short enough for a campaign of thousands of
// runs.
//
// Prints the counts of runs by state, the progress in particle-steps, the elapsed time,
// throughput and ETA (app/campaign_timing.hpp), then a table of the counts per group of runs
// (by default one row per scene: N_x, N_y, alpha, e; `--by` picks other axes) and, on request
// (`--runs`, `--state`, `--failed`) or when at most `runs_listed_by_default` runs are
// selected, one line per run. `--where` selects runs by their parameters (app/run_filter.hpp)
// for all of it; the timing is always of the whole store (its runs share the workers).
//
// Reads the store serially without HDF5's file lock, so it works while a campaign writes the
// store (whose state columns are raw data written straight to the file) and after a crash. The
// lock file beside the store tells whether a campaign is running; a run the store shows
// `running` while no campaign runs was interrupted and resumes from its checkpoint.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/campaign_timing.hpp"
#include "app/commands.hpp"
#include "app/duration_text.hpp"
#include "app/job_start.hpp"
#include "app/json_text.hpp"
#include "app/run_filter.hpp"
#include "app/run_groups.hpp"
#include "app/store_runs.hpp"
#include "engine/store/lock_file.hpp"
#include "engine/store/store.hpp"
#include "hdf5/dataset.hpp"
#include "store/store_layout.hpp"

namespace orowan::app {
namespace {

using engine::RunStatus;

// A store of at most this many selected runs lists them without --runs: one screen.
constexpr std::size_t runs_listed_by_default = 40;

struct StatusOptions {
  std::string store_path;
  bool summary_only = false;
  bool list_runs = false;
  bool failed_only = false;
  bool json = false;
  std::vector<std::string> states;  // list only runs in these states (empty: all)
  std::vector<std::string> where;   // KEY=VALUE[,VALUE...] filters
  std::string group_by = default_group_axes;
};

// A run's state as `status` names it: pending, running (or interrupted), converged (an
// adaptive run that stopped early), done, failed.
std::string state_name(RunState state, bool campaign_running) {
  switch (state) {
    case RunState::pending:
      return "pending";
    case RunState::running:
      return campaign_running ? "running" : "interrupted";
    case RunState::done:
      return "done";
    case RunState::converged:
      return "converged";
    case RunState::failed:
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

std::optional<std::time_t> job_start(const std::string& store_path) {
  const std::optional<engine::LockHolder> holder = engine::read_lock_holder(store_path + ".lock");
  if (!holder) return std::nullopt;
  return job_start_time(*holder);
}

// --state done also lists the converged runs (they are done, early).
bool listed(const StatusOptions& options, const std::string& state) {
  if (options.failed_only && state != "failed") return false;
  if (options.states.empty()) return true;
  for (const std::string& wanted : options.states)
    if (wanted == state || (wanted == "done" && state == "converged") ||
        (wanted == "pending" && state == "checkpointed"))
      return true;
  return false;
}

// The state of one run in the run list: a pending run that a cleanly stopped job checkpointed
// is "checkpointed" (it resumes from its step), apart from the crash-left "interrupted" ones.
std::string listed_state_name(const engine::RunRecord& record, bool campaign_running) {
  const RunState state = state_of(record);
  if (state == RunState::pending && record.steps_done > 0) return "checkpointed";
  return state_name(state, campaign_running);
}

// The validity verdict of the reduced runs, if `orowan reduce` has written /results/reduced.
struct Verdict {
  bool valid = false;
  std::string reason;
};

std::map<std::int64_t, Verdict> read_verdicts(const hdf5::File& file) {
  std::map<std::int64_t, Verdict> verdicts;  // run row -> verdict
  const auto reduced = [](const char* column) {
    return fmt::format("{}/{}", store_layout::reduced, column);
  };
  if (!hdf5::exists(file, reduced("numerically_valid"))) return verdicts;
  const auto run_row = hdf5::read_vector<std::int64_t>(file, reduced("run_row"));
  const auto valid = hdf5::read_vector<std::int8_t>(file, reduced("numerically_valid"));
  const std::vector<std::string> reasons =
      hdf5::Dataset::open(file, reduced("validity_reason")).read_strings();
  for (std::size_t k = 0; k < run_row.size(); ++k)
    verdicts[run_row[k]] = {valid.at(k) != 0, reasons.at(k)};
  return verdicts;
}

// Everything `status` prints, gathered once for the text and the JSON forms.
struct StatusView {
  const StatusOptions& options;
  const engine::Store& store;
  const StoreRuns& runs;
  bool running = false;
  std::string campaign_line;
  std::vector<RunFilter> filters;
  std::vector<std::size_t> selected;  // rows passing the filters
  std::vector<std::string> axes;
  std::vector<RunGroup> groups;
  RunGroup total;
  CampaignTiming timing;
  std::map<std::int64_t, Verdict> verdicts;

  bool lists_runs() const {
    if (options.summary_only) return false;
    return options.list_runs || options.failed_only || !options.states.empty() ||
           selected.size() <= runs_listed_by_default;
  }
  std::size_t count(RunState state) const { return total.counts[static_cast<std::size_t>(state)]; }
  double progress() const {
    return total.particle_steps > 0.0 ? total.finished_particle_steps / total.particle_steps : 0.0;
  }
};

std::string filter_text(const std::vector<RunFilter>& filters) {
  std::string text;
  for (const RunFilter& filter : filters) text += (text.empty() ? "" : " ") + filter.text;
  return text;
}

std::string json_optional(const std::optional<double>& value) {
  return value ? json_number(*value) : "null";
}

// The store, its campaign and the run counts.
void print_json_summary(const StatusView& view) {
  const StoreRuns& runs = view.runs;
  const bool running = view.running;
  fmt::print("  \"store\": {},\n  \"campaign\": {},\n  \"campaign_hash\": {},\n",
             json_string(view.options.store_path), json_string(view.store.campaign_name()),
             json_string(view.store.campaign_hash()));
  fmt::print("  \"campaign_running\": {},\n  \"campaign_state\": {},\n", running ? "true" : "false",
             json_string(view.campaign_line));
  std::string filters;
  for (const RunFilter& filter : view.filters)
    filters += (filters.empty() ? "" : ", ") + json_string(filter.text);
  fmt::print("  \"store_runs\": {},\n  \"where\": [{}],\n", runs.size(), filters);
  // "done" counts the converged runs too (they are done, early), as the text's runs line does.
  fmt::print(
      "  \"counts\": {{\"total\": {}, \"done\": {}, \"converged\": {}, \"{}\": {}, \"pending\": "
      "{}, \"failed\": {}}},\n",
      view.total.runs, view.count(RunState::done) + view.count(RunState::converged),
      view.count(RunState::converged), state_name(RunState::running, running),
      view.count(RunState::running), view.count(RunState::pending), view.count(RunState::failed));
  fmt::print("  \"particle_steps\": {},\n  \"progress\": {},\n",
             json_number(view.total.particle_steps), json_number(view.progress()));
}

void print_json_timing(const StatusView& view) {
  const CampaignTiming& timing = view.timing;
  fmt::print(
      "  \"timing\": {{\"ended_runs\": {}, \"first_start_utc\": {}, \"last_finish_utc\": {}, "
      "\"elapsed_until\": {}, \"elapsed_seconds\": {}, \"runs_per_hour\": {}, "
      "\"particle_steps_per_second\": {}, \"remaining_runs\": {}, "
      "\"remaining_particle_steps\": {}, \"remaining_core_seconds\": {}, \"eta_seconds\": {}, "
      "\"eta_basis\": {}, \"eta_upper_bound\": {}, \"job_start_utc\": {}, "
      "\"job_core_seconds\": {}}},\n",
      timing.ended_runs, timing.first_start ? json_string(format_utc(*timing.first_start)) : "null",
      timing.last_finish ? json_string(format_utc(*timing.last_finish)) : "null",
      !timing.first_start ? "null" : (timing.until_now ? "\"now\"" : "\"last_finish\""),
      timing.first_start ? json_number(timing.elapsed_seconds) : "null",
      json_optional(timing.runs_per_hour), json_optional(timing.particle_steps_per_second),
      timing.remaining_runs, json_number(timing.remaining_particle_steps),
      json_number(timing.remaining_core_seconds), json_optional(timing.eta_seconds),
      json_string(eta_basis_name(timing.basis)), view.runs.adaptive ? "true" : "false",
      timing.job_start ? json_string(format_utc(*timing.job_start)) : "null",
      json_number(timing.job_core_seconds));
}

// The groups of --by (none with --summary).
void print_json_groups(const StatusView& view) {
  const StatusOptions& options = view.options;
  const std::string running_key = state_name(RunState::running, view.running);
  const std::vector<std::string> titles = key_titles(view.axes);
  fmt::print("  \"group_by\": [");
  for (std::size_t k = 0; k < view.axes.size(); ++k)
    fmt::print("{}{}", k == 0 ? "" : ", ", json_string(view.axes[k]));
  fmt::print("],\n  \"groups\": [");
  for (std::size_t g = 0; g < view.groups.size() && !options.summary_only; ++g) {
    const RunGroup& group = view.groups[g];
    std::string key;
    for (std::size_t k = 0; k < titles.size(); ++k) {
      const bool text = titles[k] == "kind";
      key += fmt::format("\"{}\": {}, ", titles[k],
                         group.labels[k] == "-"
                             ? "null"
                             : (text ? json_string(group.labels[k]) : json_number(group.key[k])));
    }
    const auto state = [&](RunState s) { return group.counts[static_cast<std::size_t>(s)]; };
    fmt::print(
        "{}\n    {{{}\"runs\": {}, \"pending\": {}, \"{}\": {}, \"done\": {}, \"converged\": {}, "
        "\"failed\": {}, \"particle_steps\": {}, \"progress\": {}}}",
        g == 0 ? "" : ",", key, group.runs, state(RunState::pending), running_key,
        state(RunState::running), state(RunState::done), state(RunState::converged),
        state(RunState::failed), json_number(group.particle_steps),
        json_number(group.particle_steps > 0.0
                        ? group.finished_particle_steps / group.particle_steps
                        : 0.0));
  }
  fmt::print("{}],\n", view.groups.empty() || options.summary_only ? "" : "\n  ");
}

// The listed runs (none with --summary).
void print_json_runs(const StatusView& view) {
  const StatusOptions& options = view.options;
  const StoreRuns& runs = view.runs;
  const bool running = view.running;
  fmt::print("  \"runs\": [");
  bool first = true;
  for (const std::size_t r : view.selected) {
    if (options.summary_only) break;
    const engine::RunRecord& record = runs.records[r];
    const std::string state = listed_state_name(record, running);
    if (!listed(options, state)) continue;
    const auto verdict = view.verdicts.find(static_cast<std::int64_t>(r));
    fmt::print(
        "{}\n    {{\"row\": {}, \"id\": {}, \"kind\": \"{}\", \"N_x\": {}, \"N_y\": {}, "
        "\"alpha\": {}, \"restitution\": {}, \"shear_rate\": {}, \"friction\": {}, "
        "\"state\": {}, \"steps_done\": {}, \"steps\": {}, \"numerically_valid\": {}, "
        "\"validity_reason\": {}, \"failure_reason\": {}}}",
        first ? "" : ",", r, json_string(runs.ids[r]), runs.shear(r) ? "shear" : "relaxation",
        runs.cells_x[r], runs.rows[r], json_number(runs.alpha[r]), json_number(runs.restitution[r]),
        json_number(runs.shear_rate[r]), json_number(runs.friction[r]), json_string(state),
        record.steps_done, runs.steps[r],
        verdict == view.verdicts.end() ? "null" : (verdict->second.valid ? "true" : "false"),
        verdict == view.verdicts.end() ? "null" : json_string(verdict->second.reason),
        record.status == RunStatus::failed ? json_string(record.failure_reason) : "null");
    first = false;
  }
  fmt::print("{}]\n", first ? "" : "\n  ");
}

// One JSON object: the summary, the timing, the groups and the runs.
void print_json(const StatusView& view) {
  fmt::print("{{\n");
  print_json_summary(view);
  print_json_timing(view);
  print_json_groups(view);
  print_json_runs(view);
  fmt::print("}}\n");
}

void print_timing(const StatusView& view) {
  const CampaignTiming& timing = view.timing;
  if (!timing.first_start) {
    fmt::print("elapsed   no run has ended yet\n");
  } else {
    fmt::print("elapsed   {}, {} (first start) to {}\n", duration_text(timing.elapsed_seconds),
               format_utc(*timing.first_start),
               timing.until_now ? "now" : format_utc(*timing.last_finish) + " (last finish)");
    if (timing.particle_steps_per_second) {
      fmt::print("speed     {} runs ended: {:.3g} runs/h, {:.3g} particle-steps/s\n",
                 timing.ended_runs, *timing.runs_per_hour, *timing.particle_steps_per_second);
    } else {
      fmt::print("speed     {} runs ended, too soon to measure\n", timing.ended_runs);
    }
  }
  const char* bound = view.runs.adaptive ? "; an upper bound: adaptive runs may stop early" : "";
  switch (timing.basis) {
    case EtaBasis::none_left:
      fmt::print("eta       none: every run has ended\n");
      break;
    case EtaBasis::measured:
      fmt::print(
          "eta       {} ({:.3g} cost-model core-hours left in {} runs at the pace this job "
          "measured since it started at {}{})\n",
          duration_text(*timing.eta_seconds), timing.remaining_core_seconds / 3600.0,
          timing.remaining_runs, format_utc(*timing.job_start), bound);
      break;
    case EtaBasis::cost_model:
      fmt::print(
          "eta       {} by the cost model ({:.3g} core-hours left in {} runs over the "
          "runs in flight; this job has not measured its pace yet{})\n",
          duration_text(*timing.eta_seconds), timing.remaining_core_seconds / 3600.0,
          timing.remaining_runs, bound);
      break;
    case EtaBasis::unknown:
      if (timing.cost_model_slowness) {
        fmt::print(
            "eta       none: no campaign runs; the {} runs left need {:.3g} core-hours at the "
            "speed the ended runs measured ({:.3g} by the cost model{})\n",
            timing.remaining_runs,
            timing.remaining_core_seconds * *timing.cost_model_slowness / 3600.0,
            timing.remaining_core_seconds / 3600.0, bound);
      } else {
        fmt::print(
            "eta       unknown: no run has ended and no campaign runs; the cost model puts "
            "the {} runs left at {:.3g} core-hours\n",
            timing.remaining_runs, timing.remaining_core_seconds / 3600.0);
      }
      break;
  }
}

void print_groups(const StatusView& view) {
  const std::vector<std::string> titles = key_titles(view.axes);
  std::vector<std::size_t> widths;
  for (std::size_t k = 0; k < titles.size(); ++k) {
    std::size_t width = std::max<std::size_t>(titles[k].size(), 4);
    for (const RunGroup& group : view.groups) width = std::max(width, group.labels[k].size());
    widths.push_back(width);
  }
  const std::string running = state_name(RunState::running, view.running);
  const auto row = [&](const std::vector<std::string>& key, const std::string& runs,
                       const std::array<std::string, state_count>& counts,
                       const std::string& progress) {
    std::string line;
    for (std::size_t k = 0; k < key.size(); ++k) line += fmt::format("{:>{}}  ", key[k], widths[k]);
    line += fmt::format("{:>6}  {:>7}  {:>{}}  {:>6}  {:>9}  {:>6}  {:>8}", runs, counts[0],
                        counts[1], running.size(), counts[2], counts[3], counts[4], progress);
    fmt::print("{}\n", line);
  };
  const auto counted = [](const RunGroup& group) {
    std::array<std::string, state_count> counts;
    for (std::size_t s = 0; s < state_count; ++s) counts[s] = fmt::format("{}", group.counts[s]);
    return counts;
  };
  const auto percent = [](const RunGroup& group) {
    return fmt::format("{:.1f}%", group.particle_steps > 0.0
                                      ? 100.0 * group.finished_particle_steps / group.particle_steps
                                      : 0.0);
  };
  std::string by;
  for (const std::string& axis : view.axes) by += (by.empty() ? "" : ",") + axis;
  fmt::print("\nruns by {} ({} group{}):\n", by, view.groups.size(),
             view.groups.size() == 1 ? "" : "s");
  row(titles, "runs", {"pending", running, "done", "converged", "failed"}, "progress");
  for (const RunGroup& group : view.groups)
    row(group.labels, fmt::format("{}", group.runs), counted(group), percent(group));
  std::vector<std::string> total_key(titles.size(), "");
  if (!total_key.empty()) total_key[0] = "total";
  row(total_key, fmt::format("{}", view.total.runs), counted(view.total), percent(view.total));
}

void print_runs(const StatusView& view) {
  const StoreRuns& runs = view.runs;
  fmt::print(
      "\n{:>5}  {:16}  {:10}  {:>4} {:>4} {:>5} {:>11} {:>10} {:>8}  {:11}  {:>21} {:>6}  {}\n",
      "row", "id", "kind", "N_x", "N_y", "alpha", "restitution", "shear_rate", "friction", "status",
      "steps", "%", view.verdicts.empty() ? "" : "valid");
  std::size_t listed_runs = 0;
  for (const std::size_t r : view.selected) {
    const engine::RunRecord& record = runs.records[r];
    const std::string state = listed_state_name(record, view.running);
    if (!listed(view.options, state)) continue;
    ++listed_runs;
    const bool shear = runs.shear(r);
    const double percent =
        record.status == RunStatus::done
            ? 100.0
            : 100.0 * static_cast<double>(record.steps_done) / static_cast<double>(runs.steps[r]);
    const auto verdict = view.verdicts.find(static_cast<std::int64_t>(r));
    const std::string valid_column =
        verdict == view.verdicts.end() ? "" : (verdict->second.valid ? "yes" : "NO");
    fmt::print(
        "{:>5}  {:16}  {:10}  {:>4} {:>4} {:>5} {:>11} {:>10} {:>8}  {:11}  {:>10}/{:<10} {:>6.1f} "
        " "
        "{}\n",
        r, runs.ids[r], shear ? "shear" : "relaxation", runs.cells_x[r], runs.rows[r],
        runs.alpha[r], runs.restitution[r], shear ? fmt::format("{:g}", runs.shear_rate[r]) : "-",
        shear ? fmt::format("{:g}", runs.friction[r]) : "-",
        // An adaptive run that stopped early is done; say why it has fewer steps.
        state, record.steps_done, runs.steps[r], percent, valid_column);
    if (verdict != view.verdicts.end() && !verdict->second.valid) {
      fmt::print("       flagged: {}\n", verdict->second.reason);
    }
    if (record.status == RunStatus::failed) {
      fmt::print("       failed{}: {}\n",
                 record.failure_step >= 0 ? fmt::format(" at step {}", record.failure_step) : "",
                 record.failure_reason);
    }
  }
  if (listed_runs == 0) {
    std::string states;
    for (const std::string& state : view.options.states)
      states += (states.empty() ? "" : " or ") + state;
    fmt::print("       (no {} run{})\n", states.empty() ? "such" : states,
               view.filters.empty() ? "" : " among the selected ones");
  }
}

// How many pending runs a stopped job left checkpointed (they resume from their step).
std::size_t checkpointed_count(const StatusView& view) {
  std::size_t count = 0;
  for (const std::size_t r : view.selected)
    if (listed_state_name(view.runs.records[r], view.running) == "checkpointed") ++count;
  return count;
}

void print_text(const StatusView& view) {
  const StatusOptions& options = view.options;
  fmt::print("store     {}\n", options.store_path);
  fmt::print("campaign  '{}' (hash {}), {}\n", view.store.campaign_name(),
             view.store.campaign_hash(), view.campaign_line);
  const std::string selection = view.filters.empty()
                                    ? fmt::format("{} total", view.total.runs)
                                    : fmt::format("{} of {} selected by {}", view.total.runs,
                                                  view.runs.size(), filter_text(view.filters));
  const std::size_t checkpointed = checkpointed_count(view);
  fmt::print("runs      {}: {} done, {} {}, {} pending{}, {} failed\n", selection,
             view.count(RunState::done) + view.count(RunState::converged),
             view.count(RunState::running), state_name(RunState::running, view.running),
             view.count(RunState::pending),
             checkpointed == 0
                 ? ""
                 : fmt::format(" ({} checkpointed by a stopped job: they resume from their step)",
                               checkpointed),
             view.count(RunState::failed));
  fmt::print("progress  {} {:.1f}% of {:.3g} particle-steps\n", bar(view.progress()),
             100.0 * view.progress(), view.total.particle_steps);
  print_timing(view);
  if (!view.verdicts.empty()) {
    const auto valid = std::count_if(view.verdicts.begin(), view.verdicts.end(),
                                     [](const auto& entry) { return entry.second.valid; });
    fmt::print(
        "verdict   {} reduced shear runs: {} numerically valid, {} flagged (orowan reduce; "
        "docs/reduce.md)\n",
        view.verdicts.size(), valid, view.verdicts.size() - static_cast<std::size_t>(valid));
  }
  if (options.summary_only) return;
  print_groups(view);
  if (view.lists_runs()) print_runs(view);
}

// Says which filters select nothing (a typo in a value, e.g. alpha=0.5 for 0.05).
void warn_empty_selection(const StatusView& view) {
  if (!view.selected.empty() || view.filters.empty()) return;
  bool named = false;
  for (const RunFilter& filter : view.filters) {
    if (!select_runs(view.runs, {filter}).empty()) continue;
    spdlog::warn("--where {} selects no run; the store's {}: {}", filter.text, filter.key,
                 values_in_store(view.runs, filter.key));
    named = true;
  }
  if (!named) spdlog::warn("--where {}: no run passes all of them", filter_text(view.filters));
}

int show_status(const StatusOptions& options) {
  const engine::Store store = engine::Store::open_serial(options.store_path);
  const StoreRuns runs = read_store_runs(store);
  const auto [running, campaign_line] = campaign_state(options.store_path);
  std::vector<RunFilter> filters;
  for (const std::string& text : options.where) filters.push_back(parse_run_filter(text));
  std::vector<std::size_t> selected = select_runs(runs, filters);
  std::vector<std::string> axes = parse_group_axes(options.group_by);
  std::vector<RunGroup> groups = group_runs(runs, selected, axes);
  RunGroup total = total_of(groups);
  const StatusView view{
      .options = options,
      .store = store,
      .runs = runs,
      .running = running,
      .campaign_line = campaign_line,
      .filters = std::move(filters),
      .selected = std::move(selected),
      .axes = std::move(axes),
      .groups = std::move(groups),
      .total = std::move(total),
      .timing = campaign_timing(runs, running, job_start(options.store_path), std::time(nullptr)),
      .verdicts = read_verdicts(store.file())};
  warn_empty_selection(view);
  if (options.json) {
    print_json(view);
  } else {
    print_text(view);
  }
  return done;
}

// A CLI11 check from a parser that throws std::invalid_argument.
template <class Parse>
CLI::Validator parsed_by(Parse parse, const std::string& description) {
  return CLI::Validator(
      [parse](std::string& text) -> std::string {
        try {
          parse(text);
          return {};
        } catch (const std::invalid_argument& error) {
          return error.what();
        }
      },
      description);
}

}  // namespace

void add_status_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<StatusOptions>();
  CLI::App* command = app.add_subcommand(
      "status",
      "Where a campaign stands: counts of runs by state, progress, elapsed time, throughput and "
      "ETA, a table of counts per group of runs and, on request, per-run progress (also while "
      "a campaign runs on the store, and after a crash)");
  command->add_option("store", options->store_path, "the campaign's HDF5 store")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_flag("--summary", options->summary_only,
                    "only the counts, progress and timing: no group table, no run list");
  command->add_flag("--runs", options->list_runs,
                    fmt::format("list every selected run (without it the runs are listed only "
                                "when at most {} are selected, or with --state or --failed)",
                                runs_listed_by_default));
  command->add_flag("--failed", options->failed_only, "list only the failed runs (implies --runs)");
  command
      ->add_option("--state", options->states,
                   "list only runs in these states (repeatable; implies --runs): pending (includes "
                   "checkpointed), "
                   "checkpointed (a stopped job saved its progress), running, interrupted (left "
                   "running by a "
                   "crash), done (includes converged), converged, failed")
      ->check(CLI::IsMember(
          {"pending", "checkpointed", "running", "interrupted", "done", "converged", "failed"}));
  command
      ->add_option(
          "--where", options->where,
          fmt::format("select runs by parameter, KEY=VALUE[,VALUE...] (repeatable; all must "
                      "hold, any value of one may): KEY one of {}; kind=relaxation|shear; "
                      "shear_rate and friction select shear runs only. Applies to the counts, "
                      "the group table, the run list and --json; the timing is the whole store's",
                      filter_keys()))
      ->check(parsed_by([](const std::string& text) { parse_run_filter(text); },
                        "KEY=VALUE[,VALUE...]"));
  command
      ->add_option("--by", options->group_by,
                   "axes of the group table, comma-separated: size (N_x and N_y), alpha, "
                   "restitution, shear_rate, friction, kind")
      ->check(parsed_by([](const std::string& text) { parse_group_axes(text); }, "AXES"))
      ->capture_default_str();
  command->add_flag("--json", options->json,
                    "print the counts, timing, groups and runs as JSON on stdout (for scripts; "
                    "every selected run is listed; --summary, --state and --where apply)");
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
