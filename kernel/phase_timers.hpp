#pragma once
// Wall-clock time spent in each phase of the time step (as miniMD and CoMD report it: seconds
// per phase and share of the total), switched on by Simulation::enable_phase_timers. Off, a phase
// costs one predictable branch per step and reads no clock.

#include <array>
#include <chrono>
#include <cstddef>
#include <string_view>
#include <utility>

namespace orowan::kernel {

// The phases of Simulation::step_once, in the order they run.
enum class StepPhase : std::size_t {
  kick_and_drift,  // first half kick and drift of the mobile particles
  wall,            // the top wall follows its protocol
  neighbours,      // rebuild of the neighbour list (when anything moved half the skin)
  forces,          // pair forces, torques and the final half kick
  energy_balance,  // the energy meter's work integrals (when the balance is on)
  measure,         // observables, health check and dislocation core samples
  count
};

inline constexpr std::array<std::string_view, static_cast<std::size_t>(StepPhase::count)>
    step_phase_names{"kick and drift", "wall", "neighbours", "forces", "energy balance", "measure"};
// The same phases as identifiers (the store's /provenance/runs/seconds_<key> columns).
inline constexpr std::array<std::string_view, static_cast<std::size_t>(StepPhase::count)>
    step_phase_keys{"kick_and_drift", "wall", "neighbours", "forces", "energy_balance", "measure"};
inline constexpr std::size_t step_phase_count = static_cast<std::size_t>(StepPhase::count);

struct PhaseTimers {
  bool enabled = false;
  std::array<double, static_cast<std::size_t>(StepPhase::count)> seconds{};  // [s]

  // Runs `work` and, when enabled, adds its duration to `phase`; returns what `work` returns.
  template <class Work>
  decltype(auto) time(StepPhase phase, Work&& work) {
    if (!enabled) return std::forward<Work>(work)();
    const auto start = std::chrono::steady_clock::now();
    struct AddOnExit {
      double& total;
      std::chrono::steady_clock::time_point start;
      ~AddOnExit() {
        total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
    } add{seconds[static_cast<std::size_t>(phase)], start};
    return std::forward<Work>(work)();
  }

  double total() const {
    double sum = 0.0;
    for (const double s : seconds) sum += s;
    return sum;
  }
};

}  // namespace orowan::kernel
