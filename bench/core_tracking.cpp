// The cost of measuring the dislocation (kernel/dislocation_core.hpp): what the core samples add
// to a shear run with the demo campaign's recording interval.
//
// A run pays for the core on recording steps (beside the virial) and on the sampling steps in
// between (every b / (4 shear_rate H) steps, so that the unwrapped core never aliases); every
// other step is untouched. This program times, in the same process and on the same state:
//   - a shear run of the demo's (100,20) crystal, alpha 0.05, e 0.4 (the demo's record interval
//     of 500 steps), which includes the samples;
//   - one core sample (contact numbers + clusters + centre), repeated;
// and prints the samples' share of the run, samples x cost per sample / run time, beside the
// per-sample cost in steps. Reference: the run itself (the share is of its own wall time).
//   build/bench/core_tracking [--shear-rate R] [--mu-p M] [--steps N] [--repeats K]

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>

#include "kernel/simulation.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The cost of the dislocation core samples in a demo-sized shear run"};
  double shear_rate = 1.0, friction = 0.0;
  long steps = 50000, record_interval = 500;
  int repeats = 3;
  app.add_option("--shear-rate", shear_rate, "[1/s]")->capture_default_str();
  app.add_option("--mu-p", friction, "particle friction")->capture_default_str();
  app.add_option("--steps", steps, "shear steps timed")->capture_default_str();
  app.add_option("--repeats", repeats, "the fastest of this many counts")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  orowan::kernel::Scene scene;
  scene.shape = {100, 20, 0.05};
  orowan::kernel::Simulation relaxed(scene);
  relaxed.start_relaxation();
  relaxed.advance(20000);

  double run_seconds = 1e300, sample_seconds = 1e300;
  long interval = 0;
  for (int r = 0; r < repeats; ++r) {
    orowan::kernel::Simulation simulation = relaxed;
    simulation.start_shear({shear_rate, friction});
    interval = simulation.core_sampling_interval();
    const Clock::time_point start = Clock::now();
    simulation.advance(steps, record_interval, [](const orowan::kernel::Observables&) {});
    run_seconds = std::min(run_seconds, seconds_since(start));

    orowan::kernel::DislocationFinder finder;
    finder.link_distance = orowan::kernel::core_link_distance_over_b * 0.95e-3;
    constexpr int samples = 2000;
    const Clock::time_point sample_start = Clock::now();
    int checksum = 0;
    for (int k = 0; k < samples; ++k) {
      const std::vector<int> contacts = simulation.contact_numbers();
      checksum +=
          finder
              .find(simulation.particles(), simulation.box(), simulation.neighbor_list(), contacts)
              .core_size;
    }
    sample_seconds = std::min(sample_seconds, seconds_since(sample_start) / samples);
    if (checksum == 42) fmt::print(" ");  // keeps the loop
  }
  const double samples_per_run =
      static_cast<double>(steps / record_interval) +
      static_cast<double>(steps / interval - steps / std::lcm(interval, record_interval));
  const double step_seconds = run_seconds / static_cast<double>(steps);
  fmt::print(
      "run: (100,20) alpha 0.05 e 0.4 rate {} mu_p {}: {} steps in {:.3f} s, "
      "{:.3g} s per step\n",
      shear_rate, friction, steps, run_seconds, step_seconds);
  fmt::print(
      "core sample: {:.3g} s = {:.2f} steps; {} per run (records every {}, samples every "
      "{} steps)\n",
      sample_seconds, sample_seconds / step_seconds, samples_per_run, record_interval, interval);
  fmt::print("bench core tracking: {:.2f}% of the run's time (target < 2%)\n",
             100.0 * samples_per_run * sample_seconds / run_seconds);
  return 0;
}
