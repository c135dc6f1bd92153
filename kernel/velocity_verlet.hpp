#pragma once
// Velocity-Verlet pieces for the mobile particles, in the order of LAMMPS fix nve/sphere:
//   initial_integrate: v += (dt/2) F/m,  x += dt v,  omega += (dt/2) T/I
//   (forces)
//   final_integrate:   v += (dt/2) F/m,  omega += (dt/2) T/I

#include <algorithm>
#include <cstddef>

#include "neighbor_list.hpp"
#include "particles.hpp"

namespace orowan::kernel {

// Half kick and drift of particles [begin, end); returns the largest squared displacement
// since the neighbour list was built [m^2] (the rebuild criterion, computed while the
// positions are in registers).
inline double half_kick_and_drift(Particles& p, std::size_t begin, std::size_t end,
                                  double time_step, double inverse_mass,
                                  const NeighborList& list) {
  const double half_dt_over_m = 0.5 * time_step * inverse_mass;
  double* const x = p.x.data();
  double* const y = p.y.data();
  double* const vx = p.vx.data();
  double* const vy = p.vy.data();
  const double* const fx = p.fx.data();
  const double* const fy = p.fy.data();
  const double* const x0 = list.x_at_build.data();
  const double* const y0 = list.y_at_build.data();
  double max_displacement_squared = 0.0;
#pragma omp simd reduction(max : max_displacement_squared)
  for (std::size_t i = begin; i < end; ++i) {
    vx[i] += half_dt_over_m * fx[i];
    vy[i] += half_dt_over_m * fy[i];
    x[i] += time_step * vx[i];
    y[i] += time_step * vy[i];
    const double dx = x[i] - x0[i];
    const double dy = y[i] - y0[i];
    max_displacement_squared = std::max(max_displacement_squared, dx * dx + dy * dy);
  }
  return max_displacement_squared;
}

inline void half_kick(Particles& p, std::size_t begin, std::size_t end, double time_step,
                      double inverse_mass) {
  const double half_dt_over_m = 0.5 * time_step * inverse_mass;
  double* const vx = p.vx.data();
  double* const vy = p.vy.data();
  const double* const fx = p.fx.data();
  const double* const fy = p.fy.data();
#pragma omp simd
  for (std::size_t i = begin; i < end; ++i) {
    vx[i] += half_dt_over_m * fx[i];
    vy[i] += half_dt_over_m * fy[i];
  }
}

inline void half_kick_spins(Particles& p, std::size_t begin, std::size_t end, double time_step,
                            double inverse_inertia) {
  const double half_dt_over_inertia = 0.5 * time_step * inverse_inertia;
  double* const omega = p.omega.data();
  const double* const torque = p.torque.data();
#pragma omp simd
  for (std::size_t i = begin; i < end; ++i) omega[i] += half_dt_over_inertia * torque[i];
}

}  // namespace orowan::kernel
