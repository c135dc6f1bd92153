#pragma once
// The speed-against-error report as text (stdout) and CSV (bench/accuracy.md explains both).
//
//   accuracy_runs.csv        one row per shear run: time step, status, steady values, their
//                            errors and deviations from the dt/2 reference, speed
//   accuracy_run_length.csv  the run-length study: mu_b and its error over the final 20% and
//                            50% of the first L/16 .. L of the run at dt_0
//   accuracy_exponents.csv   the fitted error ~ strain^p law of each case and window
//   accuracy_series.csv      the recorded series of the run at dt_0 of each case (to see the
//                            transient and the fluctuations the windows average)

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bench/accuracy_plan.hpp"
#include "bench/accuracy_statistics.hpp"
#include "kernel/failure.hpp"

namespace orowan::bench {

// One shear run and what the report derives from it.
struct AccuracyRow {
  std::string path;
  ShearCase shear_case;
  double multiplier = 1.0;
  double time_step = 0.0;  // [s]
  long steps = 0;          // steps done (the whole run, also past the sweep strain)
  long record_interval = 0;
  std::optional<kernel::Failure> failure;
  double failure_strain = 0.0;
  bool is_reference = false;           // the dt/2 run of the reference path
  std::optional<SteadyValues> steady;  // over the final window of the sweep strain
  double run_strain = 0.0;             // strain of the prefix the steady values come from
  std::size_t records = 0;             // records in that prefix
  // (x - x_ref) / sqrt(err^2 + err_ref^2) against the reference run of the same case.
  double deviation_stress_ratio = std::nan("");
  double deviation_sigma_yy = std::nan("");
  double deviation_coordination_deficit = std::nan("");
  double particle_steps_per_second = 0.0;  // particles x steps / CPU seconds of the run
  double core_seconds_per_strain = 0.0;    // CPU seconds / strain sheared
  double cpu_seconds = 0.0;
  double wall_seconds = 0.0;
  double speed_up = std::nan("");  // core-s per strain of the reference path at this dt / this
};

struct RunLengthCase {
  ShearCase shear_case;
  std::vector<RunLengthPoint> points;
  PowerLaw narrow;                               // error ~ strain^p, final 20% (steady_fraction)
  PowerLaw wide;                                 // final 50% (wide_fraction)
  double strain_for_two_percent = std::nan("");  // from the full run's narrow-window error
};

namespace detail {

inline std::string value_with_error(const stats::SteadyValue& v) {
  return fmt::format("{:.5g} +- {:.2g}{}", v.mean, v.error, v.reliable ? "" : "*");
}

inline std::string deviation(double z, bool reference) {
  if (reference) return "ref";
  if (std::isnan(z)) return "-";
  return fmt::format("{:+.1f}", z);
}

inline std::string csv_text(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

inline std::string csv_number(double value) {
  return std::isfinite(value) ? fmt::format("{:.10g}", value) : std::string();
}

inline std::ofstream open_csv(const std::string& path) {
  std::ofstream file(path);
  if (!file) throw std::runtime_error("cannot write " + path);
  return file;
}

}  // namespace detail

inline std::string case_title(const ShearCase& c) {
  return fmt::format("rate {} /s, mu_p {}", c.shear_rate, c.friction);
}

inline void print_budget(const AccuracyPlan& plan, const AccuracyBudget& budget,
                         std::size_t particles, double scale) {
  const double dt0 = plan.scene.time_step;
  const kernel::BicrystalGeometry geometry =
      kernel::bicrystal_geometry(plan.scene.shape, plan.scene.material);
  const double pass_strain = geometry.lattice_spacing / geometry.box.height;
  fmt::print(
      "Budget (scale {}; {} particles; speeds {:.2g} / {:.2g} particle-steps/s per core "
      "without / with friction, engine/campaign/cost_model.hpp)\n",
      scale, particles, engine::calibrated_kernel_speed().frictionless,
      engine::calibrated_kernel_speed().frictional);
  fmt::print("  relaxation: {} steps at dt = {:.3g} s ({:.3g} s, mu_p = 0), ~{:.0f} core-s\n",
             budget.relaxation_steps, plan.time_step(plan.reference_multiplier),
             plan.relaxation_time, budget.relaxation_core_seconds);
  fmt::print(
      "  shear: {:.3g} strain per run ({:.1f} dislocation passes of strain b/H = {:.4f}), "
      "{:.3g} at dt_0 for the run-length study; a record every {:.3g} strain\n",
      plan.sweep_strain, plan.sweep_strain / pass_strain, pass_strain, plan.run_length_strain,
      plan.record_strain);
  fmt::print("  time steps m dt_0, dt_0 = {:.3g} s: m = ", dt0);
  for (const double m : plan.multipliers) fmt::print("{} ", m);
  fmt::print("then +1 until a run fails (at most {}); linear stability bound m = {:.2f}\n",
             plan.max_multiplier, linear_stability_multiplier(plan));
  fmt::print(
      "  frictional runs: stick contacts' spins are stable up to m = {:.2f} (dt_spin, "
      "kernel/stability.hpp); above it their contacts slide where they should stick\n",
      kernel::max_stable_spin_time_step(plan.scene.material, plan.scene.shape.alpha,
                                        plan.scene.restitution) /
          dt0);
  fmt::print("  {:>8} {:>6} {:>6} {:>8} {:>12} {:>9}\n", "rate", "mu_p", "m", "strain", "steps",
             "core-s");
  for (const PlannedShearRun& run : budget.runs) {
    fmt::print("  {:>8} {:>6} {:>6} {:>8.3g} {:>12} {:>9.0f}{}\n", run.shear_case.shear_rate,
               run.shear_case.friction, run.multiplier, run.strain, run.steps, run.core_seconds,
               run.extra_path ? "  (other kernel path, at the frictional speed)" : "");
  }
  fmt::print(
      "  total ~{:.0f} core-s = {:.1f} min on one idle core (runs above the stability "
      "bound are expected to fail within a few hundred steps)\n\n",
      budget.total_core_seconds, budget.total_core_seconds / 60.0);
}

inline void print_time_step_table(const AccuracyPlan& plan, const std::vector<AccuracyRow>& rows) {
  fmt::print(
      "Speed against error: ({},{}) alpha {} e {}; steady values over the final {:.0f}% of "
      "{:.3g} strain per run; dev = (x - x_ref) / sqrt(err^2 + err_ref^2), ref = the "
      "dt_0/2 run; core-s from the CPU time of the run\n",
      plan.scene.shape.cells_x, plan.scene.shape.rows, plan.scene.shape.alpha,
      plan.scene.restitution, 100.0 * plan.steady_fraction, plan.sweep_strain);
  for (const ShearCase& c : plan.cases) {
    fmt::print("\n{}\n", case_title(c));
    fmt::print("  {:<12} {:>5} {:>9} {:>24} {:>6} {:>24} {:>6} {:>20} {:>6} {:>9} {:>13} {:>7}\n",
               "path", "m", "dt [s]", "mu_b", "dev", "sigma_yy [Pa]", "dev", "N(6-Z)", "dev",
               "p-steps/s", "core-s/strain", "speedup");
    for (const AccuracyRow& r : rows) {
      if (r.shear_case.shear_rate != c.shear_rate || r.shear_case.friction != c.friction) continue;
      const std::string head =
          fmt::format("  {:<12} {:>5} {:>9.3g}", r.path, r.multiplier, r.time_step);
      if (r.failure) {
        fmt::print("{} failed at step {} (strain {:.3g}): {}\n", head, r.failure->step,
                   r.failure_strain, r.failure->reason);
        continue;
      }
      if (!r.steady) {
        fmt::print("{} too few records for steady values ({})\n", head, r.records);
        continue;
      }
      const SteadyValues& s = *r.steady;
      fmt::print("{} {:>24} {:>6} {:>24} {:>6} {:>20} {:>6} {:>9.2g} {:>13.3g} {:>7}\n", head,
                 detail::value_with_error(s.stress_ratio),
                 detail::deviation(r.deviation_stress_ratio, r.is_reference),
                 detail::value_with_error(s.sigma_yy),
                 detail::deviation(r.deviation_sigma_yy, r.is_reference),
                 detail::value_with_error(s.coordination_deficit),
                 detail::deviation(r.deviation_coordination_deficit, r.is_reference),
                 r.particle_steps_per_second, r.core_seconds_per_strain,
                 std::isnan(r.speed_up) ? std::string("-") : fmt::format("{:.2f}", r.speed_up));
    }
  }
  fmt::print(
      "\n  * series too short for a reliable block-averaged error (the value shown is the "
      "largest blocking estimate, in practice a lower bound)\n\n");
}

inline void print_run_length_table(const AccuracyPlan& plan,
                                   const std::vector<RunLengthCase>& cases) {
  fmt::print(
      "Run length and averaging window at dt_0 (reference path): error of mu_b over the "
      "final {:.0f}% and {:.0f}% of the first L/2^k of the run\n",
      100.0 * plan.steady_fraction, 100.0 * plan.wide_fraction);
  for (const RunLengthCase& c : cases) {
    fmt::print("\n{}\n", case_title(c.shear_case));
    fmt::print("  {:>10} {:>8} {:>24} {:>8} {:>8} {:>24} {:>8}\n", "run strain", "window",
               "mu_b (final 20%)", "rel.err", "window", "mu_b (final 50%)", "rel.err");
    for (std::size_t i = 0; i + 1 < c.points.size(); i += 2) {
      const RunLengthPoint& narrow = c.points[i];
      const RunLengthPoint& wide = c.points[i + 1];
      const auto relative = [](const RunLengthPoint& p) {
        return p.steady.stress_ratio.error / std::fabs(p.steady.stress_ratio.mean);
      };
      fmt::print("  {:>10.3g} {:>8.3g} {:>24} {:>8.2g} {:>8.3g} {:>24} {:>8.2g}\n",
                 narrow.run_strain, narrow.steady.window_strain,
                 detail::value_with_error(narrow.steady.stress_ratio), relative(narrow),
                 wide.steady.window_strain, detail::value_with_error(wide.steady.stress_ratio),
                 relative(wide));
    }
    const auto law = [](const PowerLaw& p) {
      return std::isnan(p.exponent) ? std::string("-")
                                    : fmt::format("{:.2f} +- {:.2f} ({} points)", p.exponent,
                                                  p.exponent_error, p.points);
    };
    fmt::print("  error ~ strain^p: p = {} (final 20%), {} (final 50%); expected -0.5\n",
               law(c.narrow), law(c.wide));
    fmt::print(
        "  strain for a 2% error of mu_b (final 20%, 1/sqrt(strain) from the full run): "
        "{:.3g}\n",
        c.strain_for_two_percent);
  }
  fmt::print("\n");
}

inline void write_runs_csv(const std::string& path, const std::vector<AccuracyRow>& rows) {
  std::ofstream file = detail::open_csv(path);
  file << "path,shear_rate,friction,time_step_multiplier,time_step,status,failure_step,"
          "failure_strain,failure_reason,steps,record_interval,run_strain,records,"
          "window_strain,window_records,mu_b,mu_b_error,mu_b_reliable,mu_b_block_size,"
          "mu_b_deviation,sigma_yy,sigma_yy_error,sigma_yy_reliable,sigma_yy_deviation,"
          "coordination_deficit,coordination_deficit_error,coordination_deficit_reliable,"
          "coordination_deficit_deviation,is_reference,particle_steps_per_second,"
          "core_seconds_per_strain,cpu_seconds,wall_seconds,speed_up\n";
  using detail::csv_number;
  for (const AccuracyRow& r : rows) {
    file << r.path << ',' << csv_number(r.shear_case.shear_rate) << ','
         << csv_number(r.shear_case.friction) << ',' << csv_number(r.multiplier) << ','
         << csv_number(r.time_step) << ',' << (r.failure ? "failed" : "ok") << ','
         << (r.failure ? std::to_string(r.failure->step) : "") << ','
         << (r.failure ? csv_number(r.failure_strain) : "") << ','
         << detail::csv_text(r.failure ? r.failure->reason : "") << ',' << r.steps << ','
         << r.record_interval << ',' << csv_number(r.run_strain) << ',' << r.records << ',';
    if (r.steady) {
      const SteadyValues& s = *r.steady;
      file << csv_number(s.window_strain) << ',' << s.window_records << ','
           << csv_number(s.stress_ratio.mean) << ',' << csv_number(s.stress_ratio.error) << ','
           << int{s.stress_ratio.reliable} << ',' << s.stress_ratio.block_size << ','
           << csv_number(r.deviation_stress_ratio) << ',' << csv_number(s.sigma_yy.mean) << ','
           << csv_number(s.sigma_yy.error) << ',' << int{s.sigma_yy.reliable} << ','
           << csv_number(r.deviation_sigma_yy) << ',' << csv_number(s.coordination_deficit.mean)
           << ',' << csv_number(s.coordination_deficit.error) << ','
           << int{s.coordination_deficit.reliable} << ','
           << csv_number(r.deviation_coordination_deficit) << ',';
    } else {
      constexpr int steady_fields = 15;  // window_strain ... coordination_deficit_deviation
      file << std::string(steady_fields, ',');
    }
    file << int{r.is_reference} << ',' << csv_number(r.particle_steps_per_second) << ','
         << csv_number(r.core_seconds_per_strain) << ',' << csv_number(r.cpu_seconds) << ','
         << csv_number(r.wall_seconds) << ',' << csv_number(r.speed_up) << '\n';
  }
}

inline void write_run_length_csv(const std::string& path, const std::vector<RunLengthCase>& cases) {
  std::ofstream file = detail::open_csv(path);
  file << "shear_rate,friction,run_strain,window_fraction,window_strain,window_records,mu_b,"
          "mu_b_error,mu_b_reliable,mu_b_block_size\n";
  using detail::csv_number;
  for (const RunLengthCase& c : cases) {
    for (const RunLengthPoint& p : c.points) {
      const stats::SteadyValue& v = p.steady.stress_ratio;
      file << csv_number(c.shear_case.shear_rate) << ',' << csv_number(c.shear_case.friction) << ','
           << csv_number(p.run_strain) << ',' << csv_number(p.window_fraction) << ','
           << csv_number(p.steady.window_strain) << ',' << p.steady.window_records << ','
           << csv_number(v.mean) << ',' << csv_number(v.error) << ',' << int{v.reliable} << ','
           << v.block_size << '\n';
    }
  }
}

inline void write_exponents_csv(const std::string& path, const AccuracyPlan& plan,
                                const std::vector<RunLengthCase>& cases) {
  std::ofstream file = detail::open_csv(path);
  file << "shear_rate,friction,window_fraction,exponent,exponent_error,prefactor,points,"
          "strain_for_two_percent\n";
  using detail::csv_number;
  for (const RunLengthCase& c : cases) {
    for (const auto& [fraction, law] :
         {std::pair{plan.steady_fraction, c.narrow}, std::pair{plan.wide_fraction, c.wide}}) {
      file << csv_number(c.shear_case.shear_rate) << ',' << csv_number(c.shear_case.friction) << ','
           << csv_number(fraction) << ',' << csv_number(law.exponent) << ','
           << csv_number(law.exponent_error) << ',' << csv_number(law.prefactor) << ','
           << law.points << ','
           << (fraction == plan.steady_fraction ? csv_number(c.strain_for_two_percent) : "")
           << '\n';
    }
  }
}

// One line per record of each series: strain, instantaneous -sigma_xy/sigma_yy, sigma_yy,
// N(6-Z).
inline void write_series_csv(const std::string& path,
                             const std::vector<std::pair<ShearCase, const RecordedSeries*>>& runs) {
  std::ofstream file = detail::open_csv(path);
  file << "shear_rate,friction,strain,stress_ratio,sigma_yy,coordination_deficit\n";
  using detail::csv_number;
  for (const auto& [c, series] : runs) {
    for (std::size_t t = 0; t < series->size(); ++t) {
      file << csv_number(c.shear_rate) << ',' << csv_number(c.friction) << ','
           << csv_number(series->strain()[t]) << ','
           << csv_number(stats::bulk_friction(series->sigma_xy()[t], series->sigma_yy()[t])) << ','
           << csv_number(series->sigma_yy()[t]) << ','
           << csv_number(series->coordination_deficit()[t]) << '\n';
    }
  }
}

}  // namespace orowan::bench
