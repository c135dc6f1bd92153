// orowan: a campaign engine for DEM simulations of a sheared 2D granular crystal holding one
// edge dislocation. See README.md; `orowan --help` lists the subcommands.

#include <spdlog/cfg/env.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <exception>

#include "app/commands.hpp"
#include "app/logging.hpp"
#include "app/option_suggestion.hpp"
#include "hdf5/error.hpp"
#include "hdf5/library_exit.hpp"
#include "kernel/kernel_path.hpp"
#include "support/build_info.hpp"

int main(int argc, char** argv) {
  // Before any other HDF5 call: a file left half-closed by a full disk must not crash the
  // process at exit (hdf5/library_exit.hpp).
  orowan::hdf5::skip_library_cleanup_at_exit();
  // Every HDF5 failure becomes one line of an exception (hdf5/error.hpp), never the library's
  // own stack dump on stderr; in every process, so every MPI rank too.
  orowan::hdf5::disable_automatic_error_printing();
  orowan::app::set_up_logging(orowan::app::ColorChoice::automatic);
  spdlog::cfg::load_env_levels();  // SPDLOG_LEVEL=debug etc.
  CLI::App app{
      "orowan: steady shear of a 2D granular crystal with one edge dislocation.\n"
      "A serial Hertz-Mindlin DEM kernel equivalent to LAMMPS pair_style granular, farmed\n"
      "over MPI into one parallel HDF5 store, and the reduction to the study's figures."};
  app.require_subcommand(1);
  // The kernel path is chosen when asked for, so that --version reports a bad
  // OROWAN_KERNEL_PATH instead of failing on it.
  app.set_version_flag("--version", [] {
    return std::string(OROWAN_VERSION) + " (git " + OROWAN_GIT_COMMIT + ")\n" +
           orowan::kernel::kernel_path_summary();
  });
  std::string color = "auto";
  app.add_option("--color", color,
                 "colour the log on stderr: auto (only on a terminal, not under mpirun or "
                 "Slurm, not with NO_COLOR set), always or never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
  // Global options may follow the subcommand: `orowan run x.yaml --color never`.
  app.fallthrough();
  // Before any subcommand's callback, so that everything it logs is set up.
  // Also chooses the kernel path (kernel/kernel_path.hpp) before any subcommand runs: a path
  // that OROWAN_KERNEL_PATH asks for and this CPU or build cannot run is refused here.
  app.parse_complete_callback([&color] {
    orowan::app::set_up_logging(orowan::app::color_choice(color));
    try {
      orowan::kernel::active_kernel_path();
    } catch (const orowan::kernel::KernelPathError& error) {
      throw CLI::ValidationError(orowan::kernel::kernel_path_variable, error.what());
    }
  });
  int exit_code = orowan::app::done;
  orowan::app::add_simulate_command(app, exit_code);
  orowan::app::add_plan_command(app, exit_code);
  orowan::app::add_run_command(app, exit_code);
  orowan::app::add_status_command(app, exit_code);
  orowan::app::add_reduce_command(app, exit_code);
  orowan::app::add_export_command(app, exit_code);
  orowan::app::add_claims_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ExtrasError& error) {
    app.exit(error);
    orowan::app::suggest_options(app);
    return orowan::app::bad_input;
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : orowan::app::bad_input;
  } catch (const std::exception& error) {
    spdlog::error("{}", error.what());
    return orowan::app::internal_error;
  }
  return exit_code;
}
