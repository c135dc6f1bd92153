#pragma once
// Two free spheres in a large periodic box, driven by the kernel's Simulation (its neighbour
// list, pair loop, contact law and velocity Verlet), for the collision and overlap tests.

#include <cmath>
#include <functional>

#include "kernel/simulation.hpp"

namespace orowan::kernel::test {

struct SphereState {
  double x, y, vx, vy, omega;
};

// Box of 100 d x 100 d (no periodic image comes near); both spheres mobile (no walls).
inline Simulation two_sphere_simulation(const Scene& scene, const SphereState& first,
                                        const SphereState& second) {
  const double d = scene.material.diameter;
  Particles particles;
  for (const SphereState& s : {first, second}) {
    particles.push_back(s.x, s.y);
    particles.vx.back() = s.vx;
    particles.vy.back() = s.vy;
    particles.omega.back() = s.omega;
  }
  particles.mobile_begin = 0;
  particles.mobile_end = 2;
  Box box;
  box.length = 100.0 * d;
  box.height = 100.0 * d;
  box.depth = d;
  return Simulation(scene, std::move(particles), box);
}

// Centre distance of the two spheres [m] (they stay far from the periodic boundary).
inline double centre_distance(const Simulation& simulation) {
  const Particles& p = simulation.particles();
  return std::hypot(p.x[0] - p.x[1], p.y[0] - p.y[1]);
}

// Record of one collision run by the kernel.
struct KernelCollision {
  bool separated = false;
  double contact_time = 0.0;  // [s], touch and release times interpolated linearly in r
  long contact_steps = 0;     // steps that ended with r < d
};

// Advances until the spheres have touched and separated again (or `max_steps`), calling
// `after_step` after every step. Contact start and end are located by linear interpolation of
// r(t) - d between the bracketing steps.
inline KernelCollision run_collision(Simulation& simulation, long max_steps,
                                     const std::function<void()>& after_step = {}) {
  const double d = simulation.scene().material.diameter;
  const double dt = simulation.scene().time_step;
  KernelCollision out;
  double previous_gap = centre_distance(simulation) - d;
  double touch_time = -1.0;
  for (long step = 1; step <= max_steps; ++step) {
    simulation.advance(1);
    if (after_step) after_step();
    const double gap = centre_distance(simulation) - d;
    const double crossing = (step - 1) * dt + dt * previous_gap / (previous_gap - gap);
    if (gap < 0.0) ++out.contact_steps;
    if (touch_time < 0.0 && previous_gap >= 0.0 && gap < 0.0) touch_time = crossing;
    if (touch_time >= 0.0 && previous_gap < 0.0 && gap >= 0.0) {
      out.separated = true;
      out.contact_time = crossing - touch_time;
      return out;
    }
    previous_gap = gap;
  }
  return out;
}

}  // namespace orowan::kernel::test
