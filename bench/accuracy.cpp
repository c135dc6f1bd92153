// `accuracy`: the speed-against-error report (README, "Speed against error"). How to read it:
// bench/accuracy.md. What it runs and why: bench/accuracy_plan.hpp.
//
//   1. relax the reference bicrystal once, at dt_0/2 (mu_p = 0);
//   2. for each case (shear rate 0.3, 1 /s x mu_p 0, 0.1) shear that state at dt = m dt_0 for
//      m = 0.5, 1, 1.5, 2, 3, 4, ... until a run fails, every run to the same strain (the run
//      at dt_0 goes on, for the run-length study), timing each by its CPU time;
//   3. each extra kernel path (--paths; bench/accuracy_paths.hpp) at dt_0;
//   4. steady mu_b, sigma_yy and N(6-Z) with block-averaged errors over the final 20%, their
//      deviation from the dt_0/2 run in units of the combined error, particle-steps/s and
//      core-seconds per unit strain; the error of mu_b against run length (final 20% and 50%)
//      with a fitted power law;
//   5. print the tables, write accuracy_*.csv (and the series at dt_0) into --output-dir and plot
//   them there
//      (bench/accuracy_plot.py: accuracy.png, accuracy.pdf).

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/accuracy_paths.hpp"
#include "bench/accuracy_plan.hpp"
#include "bench/accuracy_report.hpp"
#include "bench/accuracy_statistics.hpp"
#include "engine/farm/run_driver.hpp"
#include "kernel/simulation.hpp"
#include "support/child_process.hpp"

namespace {

using orowan::bench::AccuracyPlan;
using orowan::bench::AccuracyRow;
using orowan::bench::KernelPath;
using orowan::bench::RunLengthCase;
using orowan::bench::ShearCase;
using orowan::kernel::Observables;
using orowan::kernel::Simulation;
using orowan::store::RecordedSeries;

struct Options {
  double scale = 1.0;
  std::vector<std::string> cases;  // "rate:mu_p"; empty: the plan's four
  std::string output_directory = "accuracy";
  std::vector<std::string> paths = {"exact"};
  double max_multiplier = 12.0;
  bool plot = true;
};

// CPU time of the calling thread [s]: the core-seconds the run cost, whatever else shares the
// core (other processes still compete for caches on a loaded machine).
double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct ShearRun {
  AccuracyRow row;
  RecordedSeries series;
};

// Shears the relaxed crystal at m dt_0 to `strain` along `path`.
ShearRun run_shear(const AccuracyPlan& plan, const Simulation& relaxed, const KernelPath& path,
                   const ShearCase& shear_case, double multiplier, double strain) {
  const orowan::kernel::Scene scene = plan.scene_at(multiplier);
  orowan::kernel::validate(scene, /*allow_unstable_time_step=*/true);
  Simulation simulation(scene, relaxed.particles(), relaxed.box());
  simulation.health_limits() = orowan::kernel::HealthLimits{};  // the bicrystal's bounds
  path.configure(simulation);
  simulation.start_shear({shear_case.shear_rate, shear_case.friction});

  ShearRun run;
  AccuracyRow& row = run.row;
  row.path = path.name;
  row.shear_case = shear_case;
  row.multiplier = multiplier;
  row.time_step = scene.time_step;
  row.record_interval =
      orowan::bench::record_interval(plan, shear_case.shear_rate, scene.time_step);
  const long steps =
      orowan::bench::shear_steps(plan, shear_case.shear_rate, scene.time_step, strain);
  RecordedSeries& series = run.series;
  const auto records = static_cast<std::size_t>(steps / row.record_interval);
  for (std::vector<double>& column : series.columns) column.reserve(records);

  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  orowan::engine::drive_run(simulation, orowan::engine::recording_only(steps, row.record_interval),
                            &series);
  row.cpu_seconds = thread_cpu_seconds() - cpu_start;
  row.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  row.steps = simulation.step();
  row.failure = simulation.failure();
  const double strain_done =
      shear_case.shear_rate * static_cast<double>(row.steps) * scene.time_step;
  if (row.failure) row.failure_strain = strain_done;
  const double particles = static_cast<double>(simulation.particles().size());
  if (row.cpu_seconds > 0.0 && row.steps > 0) {
    row.particle_steps_per_second = particles * static_cast<double>(row.steps) / row.cpu_seconds;
    row.core_seconds_per_strain = row.cpu_seconds / strain_done;
  }
  if (row.failure) {
    spdlog::warn("{} m={} ({}): failed at step {} (strain {:.3g}): {}",
                 orowan::bench::case_title(shear_case), multiplier, path.name, row.failure->step,
                 row.failure_strain, row.failure->reason);
  } else {
    spdlog::info(
        "{} m={} ({}): {} steps to strain {:.3g} in {:.1f} CPU-s ({:.1f} s wall), "
        "{:.3g} particle-steps/s",
        orowan::bench::case_title(shear_case), multiplier, path.name, row.steps, strain_done,
        row.cpu_seconds, row.wall_seconds, row.particle_steps_per_second);
  }
  return run;
}

bool same_case(const ShearCase& a, const ShearCase& b) {
  return a.shear_rate == b.shear_rate && a.friction == b.friction;
}

// Steady values over the sweep strain, deviations from each case's reference run, speed-ups.
void derive_report_columns(const AccuracyPlan& plan, std::vector<ShearRun>& runs) {
  const std::string reference_path = orowan::bench::kernel_paths().front().name;
  for (ShearRun& run : runs) {
    AccuracyRow& row = run.row;
    row.is_reference = row.path == reference_path && row.multiplier == plan.reference_multiplier;
    if (row.failure) continue;
    row.records = orowan::bench::records_up_to(run.series, plan.sweep_strain);
    if (row.records < 4) continue;
    row.run_strain = run.series.strain()[row.records - 1];
    row.steady = orowan::bench::steady_values(run.series, row.records, plan.steady_fraction);
  }
  for (ShearRun& run : runs) {
    AccuracyRow& row = run.row;
    for (const ShearRun& other : runs) {
      const AccuracyRow& o = other.row;
      if (!same_case(o.shear_case, row.shear_case) || o.path != reference_path) continue;
      if (o.is_reference && o.steady && row.steady) {
        using orowan::bench::deviation_in_errors;
        row.deviation_stress_ratio =
            deviation_in_errors(row.steady->stress_ratio, o.steady->stress_ratio);
        row.deviation_sigma_yy = deviation_in_errors(row.steady->sigma_yy, o.steady->sigma_yy);
        row.deviation_coordination_deficit =
            deviation_in_errors(row.steady->coordination_deficit, o.steady->coordination_deficit);
      }
      if (row.path != reference_path && o.multiplier == row.multiplier && !o.failure &&
          !row.failure && row.core_seconds_per_strain > 0.0)
        row.speed_up = o.core_seconds_per_strain / row.core_seconds_per_strain;
    }
  }
}

std::vector<RunLengthCase> run_length_cases(const AccuracyPlan& plan,
                                            const std::vector<ShearRun>& runs) {
  const std::string reference_path = orowan::bench::kernel_paths().front().name;
  const double fractions[] = {plan.steady_fraction, plan.wide_fraction};
  std::vector<RunLengthCase> cases;
  for (const ShearRun& run : runs) {
    const AccuracyRow& row = run.row;
    if (row.path != reference_path || row.multiplier != plan.default_multiplier || row.failure)
      continue;
    RunLengthCase c;
    c.shear_case = row.shear_case;
    c.points = orowan::bench::run_length_study(run.series, plan.run_length_halvings, fractions);
    if (c.points.empty()) continue;
    c.narrow = orowan::bench::error_against_strain(c.points, plan.steady_fraction);
    c.wide = orowan::bench::error_against_strain(c.points, plan.wide_fraction);
    for (const orowan::bench::RunLengthPoint& p : c.points) {
      if (p.window_fraction != plan.steady_fraction) continue;  // the last one is the full run
      c.strain_for_two_percent = orowan::bench::strain_for_relative_error(
          p.run_strain, p.steady.stress_ratio.error, p.steady.stress_ratio.mean, 0.02);
    }
    cases.push_back(c);
  }
  return cases;
}

// bench/accuracy_plot.py on the CSVs: $OROWAN_PYTHON or the configured Python (Debian's
// matplotlib belongs to /usr/bin/python3), $OROWAN_ACCURACY_PLOT or the source tree's script.
void plot(const std::string& directory) {
  const char* python = std::getenv("OROWAN_PYTHON");
  const char* script = std::getenv("OROWAN_ACCURACY_PLOT");
  const std::vector<std::string> command = {
      python ? python : OROWAN_PYTHON, script ? script : OROWAN_ACCURACY_PLOT_SCRIPT, directory};
  const int status = orowan::support::run_program(command);
  if (status != 0) {
    spdlog::warn("plot failed (exit status {}); rerun: {} {} {}", status, command[0], command[1],
                 command[2]);
  } else {
    spdlog::info("plot: {}/accuracy.png and accuracy.pdf", directory);
  }
}

// "0.3:0.1" -> rate 0.3 /s, mu_p 0.1. Throws std::invalid_argument naming the bad entry.
ShearCase parse_case(const std::string& text) {
  const std::size_t colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no ':'");
    std::size_t used_rate = 0, used_friction = 0;
    const std::string rate = text.substr(0, colon), friction = text.substr(colon + 1);
    ShearCase c{std::stod(rate, &used_rate), std::stod(friction, &used_friction)};
    if (used_rate != rate.size() || used_friction != friction.size())
      throw std::invalid_argument("trailing characters");
    orowan::kernel::validate(orowan::kernel::ShearSettings{c.shear_rate, c.friction});
    if (!(c.shear_rate > 0.0)) throw std::invalid_argument("the shear rate must be > 0");
    return c;
  } catch (const std::exception& error) {
    throw std::invalid_argument(
        fmt::format("--cases: '{}' is not RATE:MU_P with RATE > 0 [1/s] and MU_P >= 0 ({})", text,
                    error.what()));
  }
}

int report(const Options& options) {
  AccuracyPlan plan = AccuracyPlan{}.scaled(options.scale);
  plan.max_multiplier = options.max_multiplier;
  if (!options.cases.empty()) {
    plan.cases.clear();
    for (const std::string& text : options.cases) plan.cases.push_back(parse_case(text));
  }
  const std::vector<KernelPath> paths = orowan::bench::select_kernel_paths(options.paths);
  std::vector<ShearCase> extra_runs;
  for (std::size_t p = 1; p < paths.size(); ++p)
    for (const ShearCase& c : plan.cases)
      if (paths[p].applies_to(c)) extra_runs.push_back(c);

  const orowan::kernel::Scene relaxation_scene = plan.scene_at(plan.reference_multiplier);
  Simulation relaxed(relaxation_scene);
  orowan::bench::print_budget(plan, orowan::bench::accuracy_budget(plan, extra_runs),
                              relaxed.particles().size(), options.scale);

  const long relaxation_steps = orowan::bench::relaxation_steps(plan);
  spdlog::info("relaxing at dt = {:.3g} s for {} steps", relaxation_scene.time_step,
               relaxation_steps);
  const double relaxation_start = thread_cpu_seconds();
  relaxed.start_relaxation();
  relaxed.advance(relaxation_steps, relaxation_steps);
  if (relaxed.failure()) {
    spdlog::error("relaxation failed at step {}: {}", relaxed.failure()->step,
                  relaxed.failure()->reason);
    return 1;
  }
  spdlog::info("relaxed in {:.1f} CPU-s: kinetic energy {:.3g} J, N(6-Z) {}",
               thread_cpu_seconds() - relaxation_start, relaxed.last_observables().kinetic_energy,
               relaxed.last_observables().coordination_deficit);

  std::vector<ShearRun> runs;
  for (const ShearCase& c : plan.cases) {
    for (const double m : orowan::bench::sweep_multipliers(plan)) {
      const double strain =
          m == plan.default_multiplier ? plan.run_length_strain : plan.sweep_strain;
      runs.push_back(run_shear(plan, relaxed, paths.front(), c, m, strain));
      if (runs.back().row.failure) break;
    }
    for (std::size_t p = 1; p < paths.size(); ++p) {
      if (paths[p].applies_to(c))
        runs.push_back(
            run_shear(plan, relaxed, paths[p], c, plan.default_multiplier, plan.sweep_strain));
    }
  }
  derive_report_columns(plan, runs);
  const std::vector<RunLengthCase> run_length = run_length_cases(plan, runs);

  std::vector<AccuracyRow> rows;
  for (const ShearRun& run : runs) rows.push_back(run.row);
  orowan::bench::print_time_step_table(plan, rows);
  orowan::bench::print_run_length_table(plan, run_length);

  const std::filesystem::path directory(options.output_directory);
  std::filesystem::create_directories(directory);
  orowan::bench::write_runs_csv((directory / "accuracy_runs.csv").string(), rows);
  orowan::bench::write_run_length_csv((directory / "accuracy_run_length.csv").string(), run_length);
  orowan::bench::write_exponents_csv((directory / "accuracy_exponents.csv").string(), plan,
                                     run_length);
  std::vector<std::pair<ShearCase, const RecordedSeries*>> default_series;
  for (const ShearRun& run : runs) {
    if (run.row.path == paths.front().name && run.row.multiplier == plan.default_multiplier)
      default_series.emplace_back(run.row.shear_case, &run.series);
  }
  orowan::bench::write_series_csv((directory / "accuracy_series.csv").string(), default_series);
  spdlog::info(
      "tables: {}/accuracy_runs.csv, accuracy_run_length.csv, accuracy_exponents.csv, "
      "accuracy_series.csv",
      directory.string());
  if (options.plot) plot(directory.string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{
      "Speed against error: the reference bicrystal ((100,40), alpha 0.05, e 0.4) sheared at "
      "rates 0.3 and 1 /s with mu_p 0 and 0.1 at time steps 0.5, 1, 1.5, 2, 3, 4, ... x 8.9e-6 s "
      "until a run fails; steady values, their errors and deviations, speed, and the error of "
      "mu_b against run length (bench/accuracy.md). The full report's budget is printed first "
      "(~14-31 min on one core)."};
  app.add_option("--scale", options.scale,
                 "fraction of the full run lengths (relaxation, strains, record spacing), e.g. "
                 "0.02 for a check of the pipeline (> 1 for longer runs)")
      ->check(CLI::Range(1e-4, 10.0))
      ->capture_default_str();
  app.add_option("--cases", options.cases,
                 "shear cases RATE:MU_P to run instead of 0.3:0,0.3:0.1,1:0,1:0.1")
      ->delimiter(',');
  app.add_option("--output-dir", options.output_directory, "directory for the CSVs and the plot")
      ->capture_default_str();
  app.add_option("--paths", options.paths,
                 "kernel paths to compare (the first, exact, always runs the sweep; others run "
                 "at dt_0): exact, general-law")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--max-multiplier", options.max_multiplier,
                 "largest dt / dt_0 tried if no run fails before")
      ->check(CLI::Range(3.0, 100.0))
      ->capture_default_str();
  app.add_flag("!--no-plot", options.plot, "write the CSVs only");
  CLI11_PARSE(app, argc, argv);
  try {
    return report(options);
  } catch (const std::invalid_argument& error) {
    spdlog::error("{}", error.what());
    return 2;
  } catch (const std::exception& error) {
    spdlog::error("{}", error.what());
    return 1;
  }
}
