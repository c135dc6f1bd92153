// Speed of orowan against LAMMPS on the same system, in one invocation (README, "orowan against
// LAMMPS").
//
//   1. build the default bicrystal ((100,40), alpha 0.05, e 0.4) and relax it with orowan;
//   2. for mu_p = 0 and mu_p = 0.1: shear the relaxed crystal at rate 1 for the same number of
//      steps with orowan (skin 0.5 d, its default), then with LAMMPS (Debian `lmp`, serial,
//      skin 0.3 d, newton off: its best settings here, docs/lammps.md);
//   3. print particle-steps per second of each (particles incl. walls x steps / time: orowan's
//      wall time of advance(), LAMMPS' "Loop time"), a side-by-side check that both produced the
//      same state (sigma_yy and mu_b = -sigma_xy / sigma_yy at the last step), and end with one
//      line per case:
//        bench mu_p=0: orowan 5.1e7 lammps 6.0e6 particle-steps/s ratio 8.5
//   4. print each law's divider floor (divider_floor.hpp): the fastest any kernel keeping the
//      law's correctly rounded square roots and divisions can be on this processor, as
//      particle-steps/s and as a ratio to the LAMMPS speed just measured:
//        floor mu_p=0: 12326 pairs x (3 sqrt + 1 div) = 42.0 us a step: at most 1.0e8
//        particle-steps/s, ratio 16.6; orowan reaches 69% of it
//      (bench/results/lammps_comparison-2026-12-20-floor.txt, on one line)
//
// Speeds are those of a shared machine: run it on an idle one to quote them.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "divider_floor.hpp"
#include "kernel/contact_laws.hpp"
#include "kernel/simulation.hpp"
#include "reference/lammps_run.hpp"
#include "stats/bulk_friction.hpp"

namespace {

// The CPU's name (Linux /proc/cpuinfo "model name"), so that a printed ratio says where it was
// measured: the same build runs at different speeds on different hosts.
std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
  }
  return "unknown";
}

using orowan::kernel::Observables;
using orowan::kernel::Simulation;

struct Options {
  long relaxation_steps = 100000;
  long shear_steps = 10000;  // ~7 s of LAMMPS at 6e6 particle-steps/s on 4221 particles
  double shear_rate = 1.0;
  int repeats = 1;  // timed runs of each code and case; the fastest counts
  bool keep_lammps_directory = false;
};

struct CaseResult {
  double friction = 0.0;
  orowan::bench::DividerMix divider_mix;  // of the case's contact law
  double orowan_speed = 0.0;              // particle-steps/s
  double lammps_speed = 0.0;
};

// "5.1e7": two significant digits, exponent without sign or padding.
std::string short_scientific(double value) {
  if (!(value > 0.0) || !std::isfinite(value)) return fmt::format("{}", value);
  int exponent = static_cast<int>(std::floor(std::log10(value)));
  double mantissa = value / std::pow(10.0, exponent);
  if (std::round(mantissa * 10.0) >= 100.0) {
    mantissa /= 10.0;
    ++exponent;
  }
  return fmt::format("{:.1f}e{}", mantissa, exponent);
}

double relative_difference(double a, double b) {
  return std::fabs(a - b) / std::max(std::fabs(a), std::fabs(b));
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

CaseResult run_case(const Simulation& relaxed, double friction, const Options& options) {
  const double particle_count = static_cast<double>(relaxed.particles().size());
  const double steps = static_cast<double>(options.shear_steps);
  CaseResult result;
  result.friction = friction;

  // orowan: record only the last step (the virial is computed on recording steps only).
  // Each repeat starts from the same relaxed state; the fastest counts.
  Simulation simulation = relaxed;
  double orowan_seconds = 0.0;
  for (int repeat = 0; repeat < options.repeats; ++repeat) {
    simulation = relaxed;
    simulation.start_shear({options.shear_rate, friction});
    const auto start = std::chrono::steady_clock::now();
    simulation.advance(options.shear_steps, options.shear_steps);
    const double seconds = seconds_since(start);
    orowan_seconds = repeat == 0 ? seconds : std::min(orowan_seconds, seconds);
    if (simulation.failure()) {
      throw std::runtime_error(fmt::format("orowan run failed at step {}: {}",
                                           simulation.failure()->step,
                                           simulation.failure()->reason));
    }
  }
  result.orowan_speed = particle_count * steps / orowan_seconds;
  // The divider work of the law the run used (contact_laws.hpp picks it from the kind).
  result.divider_mix =
      orowan::kernel::with_contact_law(simulation.contact_law(), {}, []<class Law>(const Law&) {
        return orowan::bench::DividerMix{Law::square_roots_per_pair, Law::divisions_per_pair};
      });
  spdlog::info("mu_p={}: orowan {} steps in {:.2f} s: {} particle-steps/s", friction,
               options.shear_steps, orowan_seconds, short_scientific(result.orowan_speed));

  // LAMMPS on the same relaxed state, observables at steps 0 and N only.
  orowan::reference::LammpsJob job;
  job.scene = relaxed.scene();
  // LAMMPS at its own best skin here (0.3 d, docs/lammps.md), not orowan's 0.5 d: each code is
  // timed at the settings that are fastest for it. The skin changes when lists are rebuilt,
  // never the forces, so both still integrate the same trajectory.
  job.scene.skin_fraction = 0.3;
  job.particles = relaxed.particles();
  job.box = relaxed.box();
  job.protocol = orowan::kernel::WallProtocol::shear;
  job.shear_rate = options.shear_rate;
  job.friction = friction;
  job.steps = options.shear_steps;
  job.observable_interval = options.shear_steps;
  job.newton_pair = false;
  orowan::reference::LammpsResult lammps;
  double lammps_seconds = 0.0;
  for (int repeat = 0; repeat < options.repeats; ++repeat) {
    lammps = orowan::reference::run_lammps(job, options.keep_lammps_directory);
    lammps_seconds =
        repeat == 0 ? lammps.loop_time.seconds : std::min(lammps_seconds, lammps.loop_time.seconds);
  }
  orowan::reference::LoopTime fastest = lammps.loop_time;
  fastest.seconds = lammps_seconds;
  result.lammps_speed = fastest.particle_steps_per_second();
  spdlog::info("mu_p={}: lammps {} steps in {:.2f} s ({} atoms): {} particle-steps/s", friction,
               fastest.steps, fastest.seconds, fastest.atoms,
               short_scientific(result.lammps_speed));

  // Same result? Both at the last step.
  const Observables& k = simulation.last_observables();
  const orowan::reference::LammpsObservables& l = lammps.observables.back();
  const double mobile = static_cast<double>(simulation.particles().mobile_count());
  const double kernel_mu_b = orowan::stats::bulk_friction(k.sigma_xy, k.sigma_yy);
  const double lammps_mu_b = orowan::stats::bulk_friction(l.sigma_xy, l.sigma_yy);
  fmt::print("check mu_p={} at step {} (strain {:.3g}):\n", friction, k.step, k.strain);
  fmt::print("  sigma_yy  orowan {:.10g} Pa  lammps {:.10g} Pa  relative difference {:.2e}\n",
             k.sigma_yy, l.sigma_yy, relative_difference(k.sigma_yy, l.sigma_yy));
  fmt::print("  mu_b      orowan {:.10g}     lammps {:.10g}     relative difference {:.2e}\n",
             kernel_mu_b, lammps_mu_b, relative_difference(kernel_mu_b, lammps_mu_b));
  fmt::print("  Z         orowan {:.10g}     lammps {:.10g}\n", k.coordination,
             static_cast<double>(l.mobile_contacts) / mobile);
  if (l.step != k.step) {
    throw std::runtime_error(
        fmt::format("LAMMPS' last observables are of step {}, orowan's of {}", l.step, k.step));
  }
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{
      "orowan against LAMMPS: particle-steps per second on the relaxed (100,40), "
      "alpha 0.05, e 0.4 crystal sheared at rate 1, mu_p = 0 and 0.1"};
  app.add_option("--relaxation-steps", options.relaxation_steps, "orowan relaxation steps")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--steps", options.shear_steps, "shear steps of each timed run")
      ->check(CLI::PositiveNumber);
  app.add_option("--repeats", options.repeats,
                 "timed runs of each code and case, the fastest counts (use 3 on a busy machine)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--keep-lammps-directory", options.keep_lammps_directory,
               "keep LAMMPS' working directories (data, input, log) for inspection");
  CLI11_PARSE(app, argc, argv);

  try {
    if (!orowan::reference::find_lammps_executable()) {
      spdlog::error("LAMMPS executable 'lmp' not on PATH; install it: apt-get install lammps");
      return 1;
    }
    const orowan::kernel::Scene scene;  // (100,40), alpha 0.05, e 0.4, dt 8.9e-6, skin 0.5 d
    Simulation relaxed{scene};
    spdlog::info("relaxing ({},{}) alpha {} e {}: {} particles ({} mobile), {} steps",
                 scene.shape.cells_x, scene.shape.rows, scene.shape.alpha, scene.restitution,
                 relaxed.particles().size(), relaxed.particles().mobile_count(),
                 options.relaxation_steps);
    const auto start = std::chrono::steady_clock::now();
    relaxed.start_relaxation();
    relaxed.advance(options.relaxation_steps);
    if (relaxed.failure()) {
      spdlog::error("relaxation failed at step {}: {}", relaxed.failure()->step,
                    relaxed.failure()->reason);
      return 1;
    }
    spdlog::info("relaxed in {:.1f} s", seconds_since(start));

    // The orowan speeds are those of the path that runs (OROWAN_KERNEL_PATH chooses another).
    fmt::print("cpu {}\norowan {}\n", cpu_model(), orowan::kernel::kernel_path_summary());
    std::vector<CaseResult> results;
    for (const double friction : {0.0, 0.1})
      results.push_back(run_case(relaxed, friction, options));
    for (const CaseResult& r : results) {
      fmt::print("bench mu_p={}: orowan {} lammps {} particle-steps/s ratio {:.1f}\n", r.friction,
                 short_scientific(r.orowan_speed), short_scientific(r.lammps_speed),
                 r.orowan_speed / r.lammps_speed);
    }
    // The divider floor of each law on the relaxed crystal's pairs (the shear changes their
    // number by well under 1%).
    const double pairs = static_cast<double>(relaxed.neighbor_list().size());
    const double particles = static_cast<double>(relaxed.particles().size());
    for (const CaseResult& r : results) {
      const double seconds_per_step =
          pairs * orowan::bench::divider_seconds_per_pair(r.divider_mix, scene.material.diameter);
      const double ceiling = particles / seconds_per_step;
      fmt::print(
          "floor mu_p={}: {} pairs x ({} sqrt + {} div) = {:.1f} us a step: at most {} "
          "particle-steps/s, ratio {:.1f}; orowan reaches {:.0f}% of it\n",
          r.friction, relaxed.neighbor_list().size(), r.divider_mix.square_roots,
          r.divider_mix.divisions, seconds_per_step * 1e6, short_scientific(ceiling),
          ceiling / r.lammps_speed, 100.0 * r.orowan_speed / ceiling);
    }
  } catch (const std::exception& error) {
    spdlog::error("{}", error.what());
    return 1;
  }
  return 0;
}
