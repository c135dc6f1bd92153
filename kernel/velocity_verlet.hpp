#pragma once
// Velocity-Verlet pieces for the mobile particles, in the order of LAMMPS fix nve/sphere:
//   initial_integrate: v += (dt/2) F/m,  x += dt v,  omega += (dt/2) T/I
//   (forces)
//   final_integrate:   v += (dt/2) F/m,  omega += (dt/2) T/I
// The final half kick is applied by the pair loop right after it has summed the forces (pass 2
// of pair_loop.hpp), with the HalfKick below; the spins' half kicks ride along with the
// velocities' (one pass over the particles each).

#include <algorithm>
#include <cstddef>

#include "isa_namespace.hpp"
#include "neighbor_list.hpp"
#include "particles.hpp"

namespace orowan::kernel {

// The half kick v += (dt/2) F/m, omega += (dt/2) T/I of the mobile particles [begin, end).
struct HalfKick {
  std::size_t begin = 0, end = 0;
  double velocity_factor = 0.0;  // dt / (2 m) [s/kg]
  double spin_factor = 0.0;      // dt / (2 I) [s/(kg m^2)]
  bool spins = false;            // also kick the spins (frictional law)
};

OROWAN_KERNEL_ISA_BEGIN

inline HalfKick half_kick_of(const Particles& p, double time_step, double inverse_mass,
                             double inverse_inertia, bool spins) {
  return {p.mobile_begin, p.mobile_end, 0.5 * time_step * inverse_mass,
          0.5 * time_step * inverse_inertia, spins};
}

// The half kick alone, v += direction (dt/2) F/m (and the spins'), direction +1 or -1 (-1 undoes
// a kick exactly: negation is exact in IEEE arithmetic). Production steps fuse the final kick
// into the pair loop's force sums; this is for the steps that need it separately (the energy
// balance reads the half-step velocities first).
inline void apply_half_kick(Particles& p, const HalfKick& kick, double direction = 1.0) {
  const double velocity_factor = direction * kick.velocity_factor;
  const double spin_factor = direction * kick.spin_factor;
  for (std::size_t i = kick.begin; i < kick.end; ++i) {
    p.vx[i] += velocity_factor * p.fx[i];
    p.vy[i] += velocity_factor * p.fy[i];
    if (kick.spins) p.omega[i] += spin_factor * p.torque[i];
  }
}

// Half kick and drift (and the spins' half kick if kick.spins); returns the largest squared
// displacement since the neighbour list was built [m^2] (the rebuild criterion, computed while
// the positions are in registers).
template <bool Spins>
double half_kick_and_drift(Particles& p, const HalfKick& kick, double time_step,
                           const NeighborList& list) {
  const double half_dt_over_m = kick.velocity_factor;
  const double half_dt_over_inertia = kick.spin_factor;
  double* const x = p.x.data();
  double* const y = p.y.data();
  double* const vx = p.vx.data();
  double* const vy = p.vy.data();
  double* const omega = p.omega.data();
  const double* const fx = p.fx.data();
  const double* const fy = p.fy.data();
  const double* const torque = p.torque.data();
  const double* const x0 = list.x_at_build.data();
  const double* const y0 = list.y_at_build.data();
  double max_displacement_squared = 0.0;
#pragma omp simd reduction(max : max_displacement_squared)
  for (std::size_t i = kick.begin; i < kick.end; ++i) {
    vx[i] += half_dt_over_m * fx[i];
    vy[i] += half_dt_over_m * fy[i];
    if constexpr (Spins) omega[i] += half_dt_over_inertia * torque[i];
    x[i] += time_step * vx[i];
    y[i] += time_step * vy[i];
    const double dx = x[i] - x0[i];
    const double dy = y[i] - y0[i];
    max_displacement_squared = std::max(max_displacement_squared, dx * dx + dy * dy);
  }
  return max_displacement_squared;
}

inline double half_kick_and_drift(Particles& p, const HalfKick& kick, double time_step,
                                  const NeighborList& list) {
  return kick.spins ? half_kick_and_drift<true>(p, kick, time_step, list)
                    : half_kick_and_drift<false>(p, kick, time_step, list);
}

OROWAN_KERNEL_ISA_END
}  // namespace orowan::kernel
