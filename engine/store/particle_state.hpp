#pragma once
// Per-particle state stored for relaxed states and final configurations (/results/relaxed,
// /results/final), in the kernel's index order (bottom wall, mobile rows, top wall).

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/simulation.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {

struct ParticleState {
  std::vector<double> x, y;            // [m]
  std::vector<double> vx, vy;          // [m/s]
  std::vector<double> omega;           // [rad/s]
  std::vector<std::int64_t> contacts;  // touching neighbours, walls included

  std::size_t size() const { return x.size(); }
};

// The float64 members in store_layout::particle_fields order (contacts is the int64 one).
inline constexpr std::array<std::vector<double> ParticleState::*,
                            store_layout::particle_fields.size()>
    real_particle_fields = {&ParticleState::x, &ParticleState::y, &ParticleState::vx,
                            &ParticleState::vy, &ParticleState::omega};

ParticleState particle_state(const kernel::Simulation& simulation);

}  // namespace orowan::engine
