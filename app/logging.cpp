#include "app/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace orowan::app {
namespace {

bool environment_has(const char* name) {
  return std::getenv(name) != nullptr;
}

// Set by the launchers of MPI and batch jobs: Open MPI's mpirun, MPICH/Intel's PMI, PMIx
// (srun --mpi=pmix) and Slurm. Their ranks' output is collected into files.
bool under_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "SLURM_JOB_ID"})
    if (environment_has(name)) return true;
  return false;
}

std::shared_ptr<spdlog::sinks::sink> stderr_sink(bool colored) {
  return std::make_shared<spdlog::sinks::stderr_color_sink_mt>(colored ? spdlog::color_mode::always
                                                                       : spdlog::color_mode::never);
}

// Bad-input diagnostics: its own logger, unregistered, so that the patterns the commands set
// on the default logger (spdlog::set_pattern) never add a prefix to them.
spdlog::logger& diagnostic_logger() {
  static spdlog::logger logger = [] {
    spdlog::logger made("diagnostic", stderr_sink(false));
    made.set_pattern("%v");
    return made;
  }();
  return logger;
}

}  // namespace

ColorChoice color_choice(const std::string& name) {
  if (name == "auto") return ColorChoice::automatic;
  if (name == "always") return ColorChoice::always;
  if (name == "never") return ColorChoice::never;
  throw std::invalid_argument("--color " + name + ": expected auto, always or never");
}

bool colors_log(ColorChoice choice) {
  switch (choice) {
    case ColorChoice::always:
      return true;
    case ColorChoice::never:
      return false;
    case ColorChoice::automatic:
      break;
  }
  if (environment_has("NO_COLOR") || under_launcher()) return false;
  return isatty(fileno(stderr)) == 1;
}

void set_up_logging(ColorChoice choice) {
  const spdlog::level::level_enum level = spdlog::default_logger()->level();
  auto logger = std::make_shared<spdlog::logger>("", stderr_sink(colors_log(choice)));
  logger->set_level(level);
  // The time stamp of `orowan run`'s lines (app/campaign_job.cpp adds the rank), so that the
  // logs of every subcommand read alike.
  logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::set_default_logger(std::move(logger));
}

void log_input_error(const std::string& location, const std::string& problem) {
  diagnostic_logger().error("{}: error: {}", location, problem);
}

}  // namespace orowan::app
