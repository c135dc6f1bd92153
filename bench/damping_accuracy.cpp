// `damping_accuracy`: mu_b of frictional shear runs with the tangential damping integrated
// explicitly (LAMMPS, the default) or exponentially in the stick mode
// (kernel/tangential_damping.hpp), each at a step given as a multiple of dt_0 = 8.9e-6 s or of
// its scheme's spin bound (kernel/stability.hpp), against the first variant of each cell (the
// reference: today's scheme at 0.25 dt_0). docs/performance.md, "Damping beyond the spin bound",
// has the results and the command.
//
// Protocol, per (alpha, e): one relaxation at dt_0 and mu_p = 0 (as the spin audit's
// campaigns, docs/time-step-audit.md), shared by every shear run of the cell, so that the runs
// differ only in the shear's step and scheme. Each shear run lasts the same simulated time
// (the audit's 1.78 s by default) with 200 records; mu_b = -<sigma_xy>/<sigma_yy> over the
// second half with its block-averaged error (stats/bulk_friction.hpp). The validity measures
// are the reducer's (reduce/validity.hpp) with the bound check taken against the run's own
// scheme. A variant is accepted when |bias| <= max(2 combined errors, 0.3% of the reference)
// and its measures pass.
//
//   damping_accuracy --size 50,20 --alpha 0.05,0.09 --restitution 0.2,0.8 --friction 0.1
//       --rate 1,3 --variants explicit:0.25dt0,explicit:0.9bound,exponential:0.9bound
//       --output bench/results/damping-accuracy.csv
// (one line; every option has this default but --output).

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel/scene.hpp"
#include "kernel/simulation.hpp"
#include "kernel/stability.hpp"
#include "reduce/validity.hpp"
#include "stats/bulk_friction.hpp"
#include "store/recorded_series.hpp"

namespace {

using orowan::kernel::Simulation;
using orowan::kernel::TangentialDamping;

constexpr double study_time_step = 8.9e-6;  // dt_0 [s]

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// "explicit:0.25dt0", "exponential:0.9bound": a scheme and its step, in dt_0 or in the
// scheme's spin bound (capped by the normal bound t_c/5, as `policy: stable` caps).
struct Variant {
  std::string text;
  TangentialDamping scheme = TangentialDamping::explicit_half_step;
  double factor = 1.0;
  bool of_bound = false;
};

Variant parse_variant(const std::string& text) {
  Variant v;
  v.text = text;
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) throw std::invalid_argument("variant without ':': " + text);
  const std::string scheme = text.substr(0, colon), step = text.substr(colon + 1);
  if (scheme == "explicit") {
    v.scheme = TangentialDamping::explicit_half_step;
  } else if (scheme == "exponential") {
    v.scheme = TangentialDamping::exponential_stick_mode;
  } else {
    throw std::invalid_argument("unknown scheme " + scheme);
  }
  std::size_t used = 0;
  v.factor = std::stod(step, &used);
  const std::string unit = step.substr(used);
  if (unit == "bound") {
    v.of_bound = true;
  } else if (unit != "dt0") {
    throw std::invalid_argument("step unit must be dt0 or bound: " + text);
  }
  return v;
}

std::string scheme_name(TangentialDamping scheme) {
  return scheme == TangentialDamping::exponential_stick_mode ? "exponential" : "explicit";
}

struct Result {
  double time_step = 0.0;
  long steps = 0;
  bool failed = false;
  double mu_b = NAN, mu_b_error = NAN;
  orowan::reduce::Validity validity;
  double cpu_seconds = 0.0;
  double particle_steps_per_second = 0.0;
};

struct Cell {
  int cells_x = 50, rows = 20;
  double alpha = 0.05, restitution = 0.2, friction = 0.1, rate = 1.0;
};

Result shear(const Cell& cell, const Simulation& relaxed, const Variant& variant,
             double shear_time) {
  orowan::kernel::Scene scene = relaxed.scene();
  const orowan::kernel::Material& material = scene.material;
  const double spin_bound = orowan::kernel::max_stable_spin_time_step(
      material, cell.alpha, cell.restitution, variant.scheme);
  const double normal_bound = orowan::kernel::max_stable_time_step(material, cell.alpha);
  Result result;
  result.time_step = variant.of_bound ? variant.factor * std::min(spin_bound, normal_bound)
                                      : variant.factor * study_time_step;
  scene.time_step = result.time_step;
  scene.tangential_damping = variant.scheme;
  orowan::kernel::validate(scene, /*allow_unstable_time_step=*/true);
  Simulation simulation(scene, relaxed.particles(), relaxed.box());
  simulation.health_limits() = orowan::kernel::HealthLimits{};
  simulation.start_shear({cell.rate, cell.friction});
  constexpr long records = 200;
  const long record_interval =
      std::max(1L, std::lround(shear_time / result.time_step / static_cast<double>(records)));
  const long steps = records * record_interval;
  // The observables the steady value and the validity measures read.
  orowan::store::RecordedSeries series;
  const auto record = [&series](const orowan::kernel::Observables& o) {
    series.strain().push_back(o.strain);
    series.sigma_yy().push_back(o.sigma_yy);
    series.sigma_xy().push_back(o.sigma_xy);
    series.sigma_yx().push_back(o.sigma_yx);
    series.wall_force_x().push_back(o.wall_force_x);
    series.kinetic_energy().push_back(o.kinetic_energy);
    series.rotational_kinetic_energy().push_back(o.rotational_kinetic_energy);
  };
  const double cpu_start = thread_cpu_seconds();
  simulation.advance(steps, record_interval, record);
  result.cpu_seconds = thread_cpu_seconds() - cpu_start;
  result.steps = simulation.step();
  result.failed = simulation.failure().has_value();
  result.particle_steps_per_second = static_cast<double>(simulation.particles().size()) *
                                     static_cast<double>(result.steps) / result.cpu_seconds;
  if (result.failed || series.size() < 8) return result;

  constexpr double window = 0.5;
  const orowan::stats::SteadyValue mu_b =
      orowan::stats::steady_bulk_friction(series.sigma_xy(), series.sigma_yy(), window);
  result.mu_b = mu_b.mean;
  result.mu_b_error = mu_b.error;
  orowan::reduce::ShearRun run;
  run.cells_x = cell.cells_x;
  run.rows = cell.rows;
  run.alpha = cell.alpha;
  run.shear_rate = cell.rate;
  run.friction = cell.friction;
  run.restitution = cell.restitution;
  run.time_step = result.time_step;
  run.length = simulation.box().length;
  run.height = simulation.box().height;
  run.depth = simulation.box().depth;
  orowan::reduce::ValidityThresholds thresholds;
  // The reducer checks dt against the explicit bound: here against the run's own scheme's.
  thresholds.max_time_step_over_spin_bound =
      spin_bound /
      orowan::kernel::max_stable_spin_time_step(material, cell.alpha, cell.restitution);
  result.validity = orowan::reduce::assess_validity(
      run, series, orowan::stats::steady_window_begin(series.size(), window), result.mu_b, material,
      thresholds);
  return result;
}

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    values.push_back(std::stod(text.substr(start, comma - start)));
    start = comma + 1;
  }
  return values;
}

std::string csv_text(std::string text) {
  std::replace(text.begin(), text.end(), ',', ';');
  std::replace(text.begin(), text.end(), '"', '\'');
  return "\"" + text + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mu_b against the tangential damping scheme and step (bench/damping_accuracy.cpp)"};
  std::string size = "50,20", alphas = "0.05,0.09", restitutions = "0.2,0.8", frictions = "0.1",
              rates = "1,3",
              variants_text = "explicit:0.25dt0,explicit:0.9bound,exponential:0.9bound",
              output = "damping-accuracy.csv";
  double shear_time = 1.78;
  long relaxation_steps = 50000;
  app.add_option("--size", size, "N_x,N_y");
  app.add_option("--alpha", alphas);
  app.add_option("--restitution", restitutions);
  app.add_option("--friction", frictions);
  app.add_option("--rate", rates, "shear rates [1/s]");
  app.add_option("--variants", variants_text, "SCHEME:STEP, the first is the reference");
  app.add_option("--shear-time", shear_time, "simulated shear time of every run [s]");
  app.add_option("--relaxation-steps", relaxation_steps, "at dt_0, mu_p = 0");
  app.add_option("--output", output, "CSV, one row per run (appended)");
  CLI11_PARSE(app, argc, argv);

  const std::vector<double> shape = parse_list(size);
  std::vector<Variant> variants;
  {
    std::size_t start = 0;
    while (start <= variants_text.size()) {
      const std::size_t comma = std::min(variants_text.find(',', start), variants_text.size());
      variants.push_back(parse_variant(variants_text.substr(start, comma - start)));
      start = comma + 1;
    }
  }
  const bool new_file = !std::ifstream(output).good();
  std::ofstream csv(output, std::ios::app);
  if (new_file) {
    csv << "cells_x,rows,alpha,restitution,friction,shear_rate,variant,scheme,time_step,"
           "dt_over_dt0,dt_over_scheme_bound,dt_over_explicit_bound,steps,failed,mu_b,"
           "mu_b_error,reference_mu_b,reference_mu_b_error,bias,bias_in_errors,wall_mismatch,"
           "wall_mismatch_error,stress_asymmetry,stress_asymmetry_error,"
           "rotational_energy_fraction,measures_valid,accepted,cpu_seconds,"
           "particle_steps_per_second,validity_reason\n";
  }
  for (const double alpha : parse_list(alphas)) {
    for (const double restitution : parse_list(restitutions)) {
      Cell cell;
      cell.cells_x = static_cast<int>(shape.at(0));
      cell.rows = static_cast<int>(shape.at(1));
      cell.alpha = alpha;
      cell.restitution = restitution;
      orowan::kernel::Scene scene;
      scene.shape = orowan::kernel::BicrystalShape{cell.cells_x, cell.rows, alpha};
      scene.restitution = restitution;
      scene.time_step = study_time_step;
      orowan::kernel::validate(scene);
      Simulation relaxed(scene);
      relaxed.start_relaxation();
      relaxed.advance(relaxation_steps);
      spdlog::info("({},{}) alpha {} e {}: relaxed", cell.cells_x, cell.rows, alpha, restitution);
      for (const double friction : parse_list(frictions)) {
        for (const double rate : parse_list(rates)) {
          cell.friction = friction;
          cell.rate = rate;
          std::optional<Result> reference;
          for (const Variant& variant : variants) {
            const Result r = shear(cell, relaxed, variant, shear_time);
            if (!reference) reference = r;
            const orowan::kernel::Material& m = scene.material;
            const double explicit_bound =
                orowan::kernel::max_stable_spin_time_step(m, alpha, restitution);
            const double scheme_bound =
                orowan::kernel::max_stable_spin_time_step(m, alpha, restitution, variant.scheme);
            const double bias = (r.mu_b - reference->mu_b) / reference->mu_b;
            const double combined = std::hypot(r.mu_b_error, reference->mu_b_error);
            const double difference = r.mu_b - reference->mu_b;
            const bool accepted = !r.failed && r.validity.numerically_valid &&
                                  std::fabs(difference) <=
                                      std::max(2.0 * combined, 0.003 * std::fabs(reference->mu_b));
            csv << fmt::format(
                "{},{},{},{},{},{},{},{},{:.6g},{:.4f},{:.4f},{:.4f},{},{},{:.6g},{:.3g},{:.6g},"
                "{:.3g},{:.4g},{:.3g},{:.4g},{:.3g},{:.4g},{:.3g},{:.4g},{},{},{:.1f},{:.4g},{}\n",
                cell.cells_x, cell.rows, alpha, restitution, friction, rate, variant.text,
                scheme_name(variant.scheme), r.time_step, r.time_step / study_time_step,
                r.time_step / scheme_bound, r.time_step / explicit_bound, r.steps, r.failed ? 1 : 0,
                r.mu_b, r.mu_b_error, reference->mu_b, reference->mu_b_error, bias,
                combined > 0.0 ? difference / combined : 0.0, r.validity.wall_mismatch,
                r.validity.wall_mismatch_error, r.validity.stress_asymmetry,
                r.validity.stress_asymmetry_error, r.validity.rotational_energy_fraction,
                r.validity.numerically_valid ? 1 : 0, accepted ? 1 : 0, r.cpu_seconds,
                r.particle_steps_per_second, csv_text(r.validity.validity_reason));
            csv.flush();
            spdlog::info(
                "alpha {} e {} mu_p {} rate {} {}: dt {:.3g} mu_b {:.5g} +- {:.2g} "
                "(bias {:+.3f}%, {:+.1f} errors) valid {} accepted {} [{:.0f} CPU-s]",
                alpha, restitution, friction, rate, variant.text, r.time_step, r.mu_b, r.mu_b_error,
                100.0 * bias, combined > 0.0 ? difference / combined : 0.0,
                r.validity.numerically_valid, accepted, r.cpu_seconds);
          }
        }
      }
    }
  }
  return 0;
}
