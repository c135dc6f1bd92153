#include "energy_balance.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace orowan::kernel {

double mobile_kinetic_energy(const Particles& p, double mass, double inertia) {
  double v2 = 0.0, spin2 = 0.0;
  for (std::size_t i = p.mobile_begin; i < p.mobile_end; ++i) {
    v2 += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    spin2 += p.omega[i] * p.omega[i];
  }
  return 0.5 * mass * v2 + 0.5 * inertia * spin2;
}

void EnergyBalanceMeter::start(double time_step, const ContactForceSplit& split,
                               double kinetic_energy) {
  *this = EnergyBalanceMeter{};
  time_step_ = time_step;
  start_kinetic_ = kinetic_energy;
  start_normal_elastic_ = normal_elastic_ = split.normal_elastic_energy;
  start_tangential_elastic_ = tangential_elastic_ = split.tangential_elastic_energy;
}

void EnergyBalanceMeter::add_work_before_forces(const ContactForceSplit& split,
                                                const Particles& particles) {
  add(half_step_work(split, particles));
}

void EnergyBalanceMeter::add_work_after_forces(const ContactForceSplit& split,
                                               const Particles& particles) {
  normal_elastic_ = split.normal_elastic_energy;
  tangential_elastic_ = split.tangential_elastic_energy;
  add(half_step_work(split, particles));
  ++steps_;
}

// dt/2 sum_i F_i . v_i (+ T_i omega_i) over all particles for each part of the split forces, and
// -dt/2 sum over the wall particles of F_i . v_i for the wall drive (wall spins are zero).
EnergyBalanceMeter::StepWork EnergyBalanceMeter::half_step_work(const ContactForceSplit& s,
                                                                const Particles& p) const {
  const std::size_t count = p.size();
  double hertz = 0.0, damping = 0.0, tangential = 0.0, wall = 0.0;
#pragma omp simd reduction(+ : hertz, damping)
  for (std::size_t i = 0; i < count; ++i) {
    hertz += s.hertz_x[i] * p.vx[i] + s.hertz_y[i] * p.vy[i];
    damping += s.damping_x[i] * p.vx[i] + s.damping_y[i] * p.vy[i];
  }
  if (!s.tangential_x.empty()) {
#pragma omp simd reduction(+ : tangential)
    for (std::size_t i = 0; i < count; ++i) {
      tangential += s.tangential_x[i] * p.vx[i] + s.tangential_y[i] * p.vy[i] +
                    s.tangential_torque[i] * p.omega[i];
    }
  }
  // The walls: [0, mobile_begin) and [mobile_end, size).
  for (const auto& [begin, end] :
       {std::pair{std::size_t{0}, p.mobile_begin}, std::pair{p.mobile_end, count}}) {
    for (std::size_t i = begin; i < end; ++i) wall -= p.fx[i] * p.vx[i] + p.fy[i] * p.vy[i];
  }
  const double half_dt = 0.5 * time_step_;
  return {half_dt * hertz, half_dt * damping, half_dt * tangential, half_dt * wall};
}

void EnergyBalanceMeter::add(const StepWork& work) {
  hertz_work_ += work.hertz;
  damping_work_ += work.damping;
  tangential_work_ += work.tangential;
  wall_work_ += work.wall;
}

EnergyBalance EnergyBalanceMeter::balance(double kinetic_energy) const {
  EnergyBalance b;
  b.wall_work = wall_work_;
  b.kinetic_change = kinetic_energy - start_kinetic_;
  b.normal_elastic_change = normal_elastic_ - start_normal_elastic_;
  b.tangential_elastic_change = tangential_elastic_ - start_tangential_elastic_;
  // (0.0 - x rather than -x: a frictionless run prints D_t = 0, not -0.)
  b.normal_damping = 0.0 - damping_work_;
  b.tangential_dissipation = 0.0 - tangential_work_ - b.tangential_elastic_change;
  b.hertz_work = hertz_work_;
  b.steps = steps_;
  return b;
}

}  // namespace orowan::kernel
