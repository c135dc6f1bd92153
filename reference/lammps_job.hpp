#pragma once
// One LAMMPS run of the same state and protocol as a kernel simulation phase.
//
// A job starts a phase the way kernel::Simulation::start_* does: from the given particle state,
// with the bottom wall at rest, the top wall moving by its protocol (at v_w = shear_rate H for
// shear, at rest otherwise), no spin on the walls and, without friction, no spin at all. The
// first force evaluation is LAMMPS `setup` (no tangential-history update), exactly like the
// kernel's start; step s of the job is step s of the kernel phase.

#include <cstddef>
#include <vector>

#include "kernel/box.hpp"
#include "kernel/particles.hpp"
#include "kernel/scene.hpp"
#include "kernel/top_wall.hpp"

namespace orowan::reference {

struct LammpsJob {
  kernel::Scene scene;          // material, nominal e, dt and neighbour skin
  kernel::Particles particles;  // state at the start of the phase (atom id = index + 1)
  kernel::Box box;              // L (period in x), H and the layer depth d (V = L H d)
  kernel::WallProtocol protocol = kernel::WallProtocol::shear;
  double shear_rate = 0.0;  // [1/s], shear only
  double friction = 0.0;    // mu_p (0 keeps the tangential model with a zero Coulomb cap)
  long steps = 0;           // length of the run

  // Steps after which the per-particle state (x y vx vy omega fx fy torque) is dumped.
  std::vector<long> snapshot_steps;
  // Every this many steps (step 0 included) the mobile-group stress and contact count are
  // written; 0 writes none.
  long observable_interval = 0;
  // LAMMPS `newton` for pairs: off is the fastest serial setting for this system (docs/lammps.md).
  bool newton_pair = false;
};

// The particle state LAMMPS reads: the job's particles with the velocities the kernel's
// Simulation::start gives a phase (walls: bottom at rest, top at v_w in shear and at rest
// otherwise, no wall spin; no spin at all without friction).
inline kernel::Particles phase_start_state(const LammpsJob& job) {
  kernel::Particles p = job.particles;
  const double top_velocity =
      job.protocol == kernel::WallProtocol::shear ? job.shear_rate * job.box.height : 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_mobile(i)) {
      p.vx[i] = i >= p.mobile_end ? top_velocity : 0.0;
      p.vy[i] = 0.0;
      p.omega[i] = 0.0;
    } else if (job.friction == 0.0) {
      p.omega[i] = 0.0;
    }
  }
  return p;
}

}  // namespace orowan::reference
