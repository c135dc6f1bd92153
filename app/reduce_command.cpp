// `orowan reduce STORE`: steady values, fits and figures of a campaign's store (reduce/,
// docs/reduce.md). The store is opened serially, after the campaign.

#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/parameter_validators.hpp"
#include "engine/campaign/campaign.hpp"
#include "engine/store/lock_file.hpp"
#include "hdf5/error.hpp"
#include "reduce/figure_module.hpp"
#include "reduce/reduction.hpp"
#include "reduce/reduction_report.hpp"
#include "store/store_identity.hpp"

namespace orowan::app {

namespace {

struct ReduceArguments {
  std::string store;
  double window = 0.2;
  double regime_threshold = 0.5;
  std::string csv;
  std::string figures;
  bool no_figures = false;
  std::vector<int> plateau_size;
  std::optional<double> plateau_restitution;
  bool include_invalid = false;
  std::string regime = "measured";
};

// <dir>/<stem><suffix> beside the store: campaigns/demo.h5 -> campaigns/demo.reduced.csv.
std::string beside_store(const std::string& store, const std::string& suffix) {
  const std::filesystem::path path(store);
  return (path.parent_path() / (path.stem().string() + suffix)).string();
}

int reduce(const ReduceArguments& arguments) {
  const hdf5::ErrorStackSilencer silencer;  // the exceptions carry HDF5's message
  reduce::ReductionOptions options;
  options.settings.window_fraction = arguments.window;
  options.settings.regime_threshold = arguments.regime_threshold;
  if (arguments.plateau_size.size() == 2) {
    options.plateau.cells_x = arguments.plateau_size[0];
    options.plateau.rows = arguments.plateau_size[1];
  }
  options.plateau.restitution = arguments.plateau_restitution;
  options.include_invalid = arguments.include_invalid;
  options.regime =
      arguments.regime == "proxy" ? reduce::RegimeSource::proxy : reduce::RegimeSource::measured;

  // A file that is no store (a CSV table, a campaign YAML) is named as such before a lock file
  // is made beside it or any store advice is given about it.
  if (const store_layout::StoreFileIdentity identity =
          store_layout::identify_store_file(arguments.store);
      identity.kind != store_layout::StoreFileKind::store) {
    spdlog::error("{}: {} ({})", arguments.store,
                  identity.kind == store_layout::StoreFileKind::unreadable
                      ? "cannot be read as an orowan store"
                      : "not an orowan store",
                  identity.reason);
    return bad_input;
  }

  // The campaign's own lock (engine/store/lock_file.hpp): no campaign writes the store while it
  // is reduced and written into, and a running one makes `reduce` refuse.
  std::optional<engine::LockFile> lock;
  try {
    lock.emplace(engine::LockFile::acquire(arguments.store + ".lock"));
  } catch (const engine::StoreBusy& error) {
    spdlog::error(
        "{}: a campaign is running on it ({}); reduce it when the campaign ends, or "
        "reduce a copy",
        arguments.store, error.what());
    return store_busy;
  }
  reduce::Reduction reduction;
  try {
    // Stores older than the /campaign material attributes: the material from the stored YAML,
    // whose time step was judged when the campaign ran (so it is not judged again).
    const auto legacy_material = [](const std::string& yaml, const std::string& where) {
      return engine::parse_campaign(yaml, where, /*allow_unstable_time_step=*/true).material;
    };
    reduction = reduce::reduce_store(arguments.store, options, legacy_material);
  } catch (const hdf5::Error& error) {
    spdlog::error("{}: cannot read the store: {}", arguments.store, error.what());
    return bad_input;
  } catch (const engine::CampaignError& error) {
    spdlog::error("{}: the campaign stored in it is invalid: {}", arguments.store, error.what());
    return bad_input;
  } catch (const std::runtime_error& error) {
    spdlog::error("{}", error.what());
    return bad_input;
  }
  if (reduction.runs.empty()) {
    // Said up front: an empty table and "no data" figures look like a reduction gone wrong.
    spdlog::warn(
        "{}: no shear run has finished, so the table is empty and the figures say \"no data\" "
        "(`orowan status {}` shows where the campaign stands)",
        arguments.store, arguments.store);
  }
  std::cout << reduce::format_report(reduction) << std::flush;

  reduce::write_reduction(arguments.store, reduction);
  const std::string csv =
      arguments.csv.empty() ? beside_store(arguments.store, ".reduced.csv") : arguments.csv;
  reduce::write_csv(csv, reduction.runs);
  const std::string units = reduce::csv_units_path(csv);
  reduce::write_csv_units(units);
  lock->release();
  spdlog::info("reduced table: {}:/results/reduced and {} (units: {})", arguments.store, csv,
               units);

  if (arguments.no_figures) return done;
  const std::string figures =
      arguments.figures.empty() ? beside_store(arguments.store, "_figures") : arguments.figures;
  try {
    const reduce::FigureTools tools = reduce::find_figure_tools();
    std::filesystem::create_directories(figures);
    reduce::make_figures(tools, arguments.store, figures);
  } catch (const std::exception& error) {
    spdlog::error("{}", error.what());
    return internal_error;
  }
  spdlog::info("figures: {}/", figures);
  return done;
}

}  // namespace

void add_reduce_command(CLI::App& app, int& exit_code) {
  auto arguments = std::make_shared<ReduceArguments>();
  CLI::App* command = app.add_subcommand(
      "reduce",
      "Steady values with block-averaged errors, mu_b, I, v_d/v_s and N(6-Z) alpha^{3/2} of "
      "every done shear run, the plateau and empirical fits, the collapse quality of v_d/v_s "
      "and I, written to STORE:/results/reduced and a CSV file, and the study's figures");
  command->add_option("store", arguments->store, "HDF5 store of a campaign")
      ->required()
      ->check(CLI::ExistingFile);
  check_shown(command
                  ->add_option("--window,--steady_fraction,--steady-fraction", arguments->window,
                               "final fraction of each recorded series averaged for steady values "
                               "(simulate's --steady_fraction)")
                  ->capture_default_str(),
              CLI::Validator(
                  [](const std::string& text) {
                    double value = 0.0;
                    const bool number = CLI::detail::lexical_cast(text, value);
                    return number && value > 0.0 && value <= 1.0 ? std::string()
                                                                 : std::string("must be in (0, 1]");
                  },
                  "in (0, 1]"));
  command
      ->add_option("--regime_threshold,--regime-threshold", arguments->regime_threshold,
                   "single-dislocation regime: N(6-Z) alpha^{3/2} <= this")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--csv", arguments->csv,
                      "CSV file of the reduced table [default: STORE's name + .reduced.csv]");
  command->add_option("--figures", arguments->figures,
                      "directory of the figures (PNG and PDF) [default: STORE's name + _figures]");
  command->add_flag("--no_figures,--no-figures", arguments->no_figures, "skip the figures");
  command
      ->add_option("--plateau_size,--plateau-size", arguments->plateau_size,
                   "plateau fit only over this size, e.g. --plateau-size 400 40")
      ->expected(2);
  command
      ->add_option("--plateau_restitution,--plateau-restitution", arguments->plateau_restitution,
                   "plateau fit only over this nominal e")
      ->check(in_closed_interval(0.0, 1.0));
  command->add_flag("--include_invalid,--include-invalid", arguments->include_invalid,
                    "fit runs whose validity verdict failed too (they are left out by default; "
                    "numerically_valid and validity_reason in the table say why)");
  command
      ->add_option("--regime", arguments->regime,
                   "single-dislocation runs for the fits: measured (one defect cluster gliding "
                   "at the Orowan velocity) or proxy (N(6-Z) alpha^{3/2} <= --regime-threshold)")
      ->capture_default_str()
      ->check(CLI::IsMember({"measured", "proxy"}));
  command->callback([arguments, &exit_code] { exit_code = reduce(*arguments); });
}

}  // namespace orowan::app
