#pragma once
// Per-particle state stored for relaxed states and final configurations (/results/relaxed,
// /results/final), in the kernel's index order (bottom wall, mobile rows, top wall).

#include <cstdint>
#include <vector>

#include "kernel/simulation.hpp"

namespace orowan::engine {

struct ParticleState {
  std::vector<double> x, y;            // [m]
  std::vector<double> vx, vy;          // [m/s]
  std::vector<double> omega;           // [rad/s]
  std::vector<std::int64_t> contacts;  // touching neighbours, walls included

  std::size_t size() const { return x.size(); }
};

ParticleState particle_state(const kernel::Simulation& simulation);

}  // namespace orowan::engine
