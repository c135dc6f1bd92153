// `orowan simulate`: one relaxation and one shear run of the bicrystal, as a campaign of one
// grid point. The options are the campaign file's keys (docs/campaigns.md), so a run tried here
// is written into a campaign by copying its values; the command writes that campaign itself and
// runs it through the same engine as `orowan run` (validation, run driver, checkpoints, store),
// into a one-run store (-o) that `orowan status`, `orowan reduce` and `orowan export` read.
// It then prints the steady stress ratio (and, when asked, the energy balance of the shear run
// and the time per phase of the step).
//
// Running the same command again finds the store complete and prints its results without
// computing; an interrupted one (Ctrl-C) resumes from its checkpoint. A store that holds
// other parameters is never overwritten: choose another -o.

#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/campaign_job.hpp"
#include "app/commands.hpp"
#include "app/logging.hpp"
#include "app/parameter_names.hpp"
#include "app/parameter_validators.hpp"
#include "engine/campaign/campaign.hpp"
#include "engine/campaign/campaign_compatibility.hpp"
#include "engine/campaign/campaign_keys.hpp"
#include "engine/store/store.hpp"
#include "kernel/energy_balance.hpp"
#include "kernel/phase_timers.hpp"
#include "kernel/scene.hpp"
#include "stats/bulk_friction.hpp"
#include "stats/steady_value.hpp"

namespace orowan::app {
namespace {

struct SimulateOptions {
  kernel::Scene scene;  // material, size, alpha, restitution, time step
  kernel::ShearSettings shear;
  // checkpoint_interval 0: a tenth of the longer run (resolved in campaign_text).
  engine::Protocol protocol = {.relaxation_steps = 100000,
                               .shear_steps = 100000,
                               .record_interval = 100,
                               .checkpoint_interval = 0,
                               .adaptive_stop = std::nullopt,
                               .snapshot_interval = std::nullopt};
  double steady_fraction = 0.2;
  bool allow_unstable_time_step = false;
  bool energy_balance = false;
  bool profile = false;
  std::string output = "simulate.h5";
};

// A YAML single-quoted scalar (quotes doubled), so that any path stays one string.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// "  key: value" for every key of `table` that `section` sets (engine/campaign/campaign_keys.hpp),
// nested sections as maps indented below their key. "{}" prints a double in its shortest form
// that reads back to the same value, so the campaign holds exactly the options.
template <class Table, class Section>
std::string yaml_keys(const Table& table, const Section& section, const std::string& indent) {
  std::string text;
  engine::for_each_key(table, [&](const auto& key) {
    using Key = std::decay_t<decltype(key)>;
    const auto& value = section.*key.member;
    if constexpr (Key::optional) {
      if (!value) return;
      if constexpr (Key::nested) {
        text += fmt::format("{}{}:\n", indent, key.name) +
                yaml_keys(engine::keys_of(std::type_identity<typename Key::Value>{}), *value,
                          indent + "  ");
      } else {
        text += fmt::format("{}{}: {}\n", indent, key.name, *value);
      }
    } else {
      text += fmt::format("{}{}: {}\n", indent, key.name, value);
    }
  });
  return text;
}

// The campaign of one grid point that the options describe.
std::string campaign_text(const SimulateOptions& options) {
  const kernel::Scene& scene = options.scene;
  engine::Protocol protocol = options.protocol;
  if (protocol.checkpoint_interval <= 0) {
    protocol.checkpoint_interval =
        std::max(1L, (std::max(protocol.relaxation_steps, protocol.shear_steps) + 9) / 10);
  }
  return fmt::format(
      "# written by `orowan simulate`\n"
      "name: simulate\n"
      "store: {}\n"
      "material:\n{}"
      "time_step: {}\n"
      "protocol:\n{}"
      "grid:\n"
      "  sizes: [[{}, {}]]\n"
      "  alpha: [{}]\n"
      "  shear_rate: [{}]\n"
      "  friction: [{}]\n"
      "  restitution: [{}]\n",
      quoted(options.output), yaml_keys(engine::material_keys, scene.material, "  "),
      scene.time_step, yaml_keys(engine::protocol_keys, protocol, "  "), scene.shape.cells_x,
      scene.shape.rows, scene.shape.alpha, options.shear.shear_rate, options.shear.friction,
      scene.restitution);
}

// The energy balance of the shear run, W_wall = dK + dU_n + dU_t + D_n + D_t + residual.
void print_energy_balance(const kernel::EnergyBalance& b) {
  fmt::print("energy balance of the shear run ({} steps) [J]:\n", b.steps);
  const auto line = [](const char* name, double value) {
    fmt::print("  {:<42} {:+.6e}\n", name, value);
  };
  line("work done by the top wall W_wall", b.wall_work);
  line("kinetic energy change dK", b.kinetic_change);
  line("Hertz (normal elastic) energy change dU_n", b.normal_elastic_change);
  line("Mindlin spring energy change dU_t", b.tangential_elastic_change);
  line("normal Tsuji damping D_n", b.normal_damping);
  line("tangential dissipation D_t", b.tangential_dissipation);
  line("residual W_wall - (dK+dU_n+dU_t+D_n+D_t)", b.residual());
  if (b.wall_work != 0.0) {
    fmt::print("  residual / W_wall = {:.3g} (O(dt^2): velocity Verlet's energy error)\n",
               b.residual() / b.wall_work);
  }
}

// Time per phase of the step over both runs and its share of the total (kernel/phase_timers.hpp).
void print_phase_times(const std::array<double, kernel::step_phase_count>& seconds) {
  double total = 0.0;
  for (const double s : seconds) total += s;
  fmt::print("time per phase of the step (relaxation and shear):\n");
  fmt::print("  {:<16} {:>10} {:>7}\n", "phase", "time [s]", "share");
  for (std::size_t k = 0; k < seconds.size(); ++k) {
    const double share = total > 0.0 ? 100.0 * seconds[k] / total : 0.0;
    fmt::print("  {:<16} {:>10.3f} {:>6.1f}%\n", kernel::step_phase_names[k], seconds[k], share);
  }
  fmt::print("  {:<16} {:>10.3f} {:>6.1f}%\n", "total", total, 100.0);
}

// What the runs of this job measured besides their results (handed on by the serial farm).
struct Measured {
  std::optional<kernel::EnergyBalance> energy_balance;
  std::array<double, kernel::step_phase_count> phase_seconds{};
  int timed_runs = 0;
};

// Reads the finished one-run store and prints its result. Exit code: done, or internal_error
// when a run failed (the store says why).
int print_results(const SimulateOptions& options, const Measured& measured) {
  const engine::Store store = engine::Store::open_serial(options.output);
  const std::vector<engine::RunRecord> records = store.runs().records();
  const char* const kinds[] = {"relaxation", "shear run"};
  for (std::size_t run = 0; run < records.size(); ++run) {
    if (records[run].status != engine::RunStatus::failed) continue;
    spdlog::error("{} failed at step {}: {} (store {})", kinds[std::min<std::size_t>(run, 1)],
                  records[run].failure_step, records[run].failure_reason, options.output);
    return internal_error;
  }
  if (options.energy_balance) {
    if (measured.energy_balance) {
      print_energy_balance(*measured.energy_balance);
    } else {
      spdlog::warn(
          "no energy balance: the shear run was not computed by this command (the "
          "store {} was already complete)",
          options.output);
    }
  }
  if (options.profile && measured.timed_runs > 0) print_phase_times(measured.phase_seconds);

  const std::size_t shear_row = 0;  // the only shear run
  const engine::RecordedSeries series =
      store.series().read(shear_row, static_cast<std::size_t>(records.back().series_length));
  if (series.size() < 2) {
    spdlog::warn("fewer than 2 records: no steady stress ratio (record_interval {})",
                 options.protocol.record_interval);
    return done;
  }
  const auto& sigma_xy = series.column("sigma_xy");
  const auto& sigma_yy = series.column("sigma_yy");
  const stats::SteadyValue stress_ratio =
      stats::steady_bulk_friction(sigma_xy, sigma_yy, options.steady_fraction);
  const stats::SteadyValue normal_stress = stats::steady_value(sigma_yy, options.steady_fraction);
  fmt::print("stress ratio mu_b = {:.5g} +- {:.2g}{} (final {:.0f}% of {} records)\n",
             stress_ratio.mean, stress_ratio.error,
             stress_ratio.reliable ? "" : " (series too short for a reliable error)",
             100 * options.steady_fraction, series.size());
  fmt::print("normal stress sigma_yy = {:.6g} +- {:.2g} Pa\n", normal_stress.mean,
             normal_stress.error);
  fmt::print("store {} (orowan status / reduce / export read it)\n", options.output);
  return done;
}

// An existing -o that holds a simulation of other parameters: refused with the option's name
// (the engine's refusal speaks of campaign files). Anything else is left to the job: a store of
// the same parameters resumes or is read, a file that is no store is refused there.
std::optional<std::string> other_parameters_in(const SimulateOptions& options,
                                               const std::string& text) {
  if (!std::filesystem::exists(options.output)) return std::nullopt;
  try {
    const engine::Campaign requested =
        engine::parse_campaign(text, "orowan simulate", options.allow_unstable_time_step);
    const engine::Store stored = engine::Store::open_serial(options.output);
    const engine::CampaignComparison comparison =
        engine::compare_with_stored(stored.campaign_yaml(), options.output + ":/campaign/yaml",
                                    requested, options.allow_unstable_time_step);
    if (comparison.relation == engine::CampaignRelation::same) return std::nullopt;
    return comparison.reason;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

int simulate(const SimulateOptions& options) {
  const std::string text = campaign_text(options);
  if (const auto difference = other_parameters_in(options, text)) {
    log_input_error("-o/--output",
                    fmt::format("{} holds a simulation of other parameters ({}); it is left as it "
                                "is: choose another -o",
                                options.output, *difference));
    return bad_input;
  }
  auto measured = std::make_shared<Measured>();
  engine::CampaignRunOptions job;
  job.campaign_path = "orowan simulate";
  job.campaign_text = text;
  job.store_path = options.output;
  job.allow_unstable_time_step = options.allow_unstable_time_step;
  job.instruments = {.phase_timers = options.profile, .energy_balance = options.energy_balance};
  job.run_ended = [measured](const engine::RunReport& report) {
    if (report.energy_balance) measured->energy_balance = report.energy_balance;
    if (!std::isnan(report.provenance.phase_seconds[0])) {
      for (std::size_t k = 0; k < kernel::step_phase_count; ++k)
        measured->phase_seconds[k] += report.provenance.phase_seconds[k];
      ++measured->timed_runs;
    }
  };
  const int code = run_campaign_job(
      job, {.store_option = "-o/--output", .generated_campaign = "orowan simulate"});
  if (code != done) return code;
  return print_results(options, *measured);
}

// "--shear_rate,--shear-rate": the option names of a campaign key or alias, with the dashed
// spelling too; a one-letter alias is a short option (-e).
std::string option_names(const std::string& name) {
  if (name.size() == 1) return "-" + name;
  std::string names = "--" + name;
  std::string dashed = name;
  for (char& c : dashed) c = c == '_' ? '-' : c;
  if (dashed != name) names += ",--" + dashed;
  return names;
}

// Adds `--<key>` (the campaign file's key, e.g. --shear_rate), its dashed spelling
// (--shear-rate) and its short aliases (app/parameter_names.hpp: --mu_p, --rate, -e) for
// `value`.
std::string key_option_names(const std::string& key) {
  std::string names = option_names(key);
  for (const auto& [alias, aliased] : parameter_aliases)
    if (aliased == key) names += "," + option_names(std::string(alias));
  return names;
}

template <class T>
CLI::Option* add_key(CLI::App& command, const std::string& key, T& value,
                     const std::string& description) {
  return command.add_option(key_option_names(key), value, description)->capture_default_str();
}

// The same option names, for an option that calls `set` with its value.
template <class T>
CLI::Option* add_key_function(CLI::App& command, const std::string& key,
                              std::function<void(const T&)> set, const std::string& description) {
  return command.add_option_function<T>(key_option_names(key), std::move(set), description);
}

// The kernel's range of the parameter of a campaign key (kernel::parameter::all: its keys are
// the campaign file's).
const kernel::ParameterRange& kernel_range(std::string_view key) {
  for (const kernel::ParameterRange* range : kernel::parameter::all)
    if (range->key == key) return *range;
  throw std::logic_error(fmt::format("no kernel range for the key {}", key));
}

// What `simulate` makes of a protocol key's 0 (its default), after the key's own description.
std::string simulate_note(std::string_view key) {
  if (key == "checkpoint_interval") return "; 0: a tenth of the longer run";
  if (key == "snapshot_interval") return "; 0: none (`orowan export --snapshot K` reads them)";
  return "";
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate",
      "One relaxation and one shear run of the bicrystal, as a campaign of one grid point (the "
      "options are the campaign file's keys; no mpirun needed). Writes a one-run store (-o) "
      "that status, reduce and export read, and prints the steady stress ratio mu_b.");
  kernel::Scene& scene = options->scene;
  kernel::Material& material = scene.material;
  // grid:
  check_shown(add_key(*command, "N_x", scene.shape.cells_x,
                      "grid.sizes [N_x, N_y]: columns of the lower half-crystal"),
              in_range(kernel::parameter::cells_x));
  check_shown(
      add_key(*command, "N_y", scene.shape.rows, "grid.sizes [N_x, N_y]: mobile rows (even)"),
      in_range(kernel::parameter::rows));
  check_shown(add_key(*command, "alpha", scene.shape.alpha,
                      "grid.alpha: overlap of nearest neighbours in units of d"),
              in_range(kernel::parameter::alpha));
  check_shown(add_key(*command, "shear_rate", options->shear.shear_rate, "grid.shear_rate [1/s]"),
              in_range(kernel::parameter::shear_rate));
  check_shown(add_key(*command, "friction", options->shear.friction,
                      "grid.friction: particle friction mu_p"),
              in_range(kernel::parameter::friction));
  check_shown(add_key(*command, "restitution", scene.restitution,
                      "grid.restitution: nominal restitution e of the tsuji damping"),
              in_range(kernel::parameter::restitution));
  // material: (the kernel's range of each, kernel/parameter_ranges.hpp, checks it here too)
  engine::for_each_key(engine::material_keys, [&](const auto& key) {
    check_shown(add_key(*command, std::string(key.name), material.*key.member,
                        fmt::format("material.{}: {}", key.name, key.description)),
                in_range(kernel_range(key.name)));
  });
  check_shown(add_key(*command, "time_step", scene.time_step,
                      "time_step dt [s], at most the stability bound (docs/campaigns.md)"),
              in_range(kernel::parameter::time_step));
  // protocol: (its counts are checked with the campaign: some against others)
  engine::for_each_key(engine::protocol_keys, [&](const auto& key) {
    using Key = std::decay_t<decltype(key)>;
    if constexpr (Key::nested) {
      return;  // adaptive_stop: the one shear run runs to its end
    } else {
      const std::string description =
          fmt::format("protocol.{}: {}{}", key.name, key.description, simulate_note(key.name));
      auto& value = options->protocol.*key.member;
      if constexpr (Key::optional) {
        using Count = typename Key::Value;
        add_key_function<Count>(
            *command, std::string(key.name),
            [&value](const Count& count) {
              value = count > 0 ? std::optional<Count>(count) : std::nullopt;
            },
            description)
            ->default_str("0");
      } else {
        add_key(*command, std::string(key.name), value, description);
      }
    }
  });
  // What simulate adds to a campaign:
  check_shown(
      command
          ->add_option("--steady_fraction,--steady-fraction,--window", options->steady_fraction,
                       "final fraction of the series averaged for the printed mu_b (reduce's "
                       "--window)")
          ->capture_default_str(),
      in_closed_interval(0.01, 1.0));
  command->add_flag("--allow_unstable_time_step,--allow-unstable-time-step",
                    options->allow_unstable_time_step,
                    "accept a time step above the stability bound (the blow-up detector still "
                    "watches the run)");
  command->add_flag("--energy_balance,--energy-balance", options->energy_balance,
                    "measure the energy balance of the shear run (wall work, kinetic and elastic "
                    "energy changes, dissipation; costs extra time) and print it at the end");
  command->add_flag("--profile", options->profile,
                    "time the phases of the step (kick and drift, wall, neighbours, forces, "
                    "energy balance, measure), print the time and share of each at the end and "
                    "keep them in the store's /provenance/runs/seconds_<phase>");
  command
      ->add_option("--output,-o,--store", options->output,
                   "the one-run HDF5 store to write (an existing store of the same parameters "
                   "is resumed or read, one of others is refused)")
      ->capture_default_str();
  command->callback([options, &exit_code] { exit_code = simulate(*options); });
}

}  // namespace orowan::app
