#include "engine/store/particle_state.hpp"

namespace orowan::engine {

ParticleState particle_state(const kernel::Simulation& simulation) {
  const kernel::Particles& p = simulation.particles();
  const std::vector<int> contacts = simulation.contact_numbers();
  return ParticleState{.x = p.x,
                       .y = p.y,
                       .vx = p.vx,
                       .vy = p.vy,
                       .omega = p.omega,
                       .contacts = std::vector<std::int64_t>(contacts.begin(), contacts.end())};
}

}  // namespace orowan::engine
