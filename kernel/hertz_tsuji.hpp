#pragma once
// Frictionless Hertz contact with Tsuji damping: the normal part of every contact law here.
//
//   n = (r_i - r_j)/r,  xi = d - r > 0,  v_n = -(v_i - v_j).n  (approach speed)
//   F_n = k_n xi^{3/2} + eta v_n,   eta = kappa(e) sqrt(m_eff k_n sqrt(xi))
// (Hertz elastic force; damping: Tsuji et al., Powder Technol. 71 (1992) 239, in the LAMMPS
// 2021 form, see tsuji_damping.hpp). No clamp on F_n: at the end of a contact the damped force
// may be attractive, as in LAMMPS without `limit_damping`.
//
// Written branch-free (the non-touching case computes with r = d, i.e. xi = 0) so that the
// generic pair loop vectorises it.

#include <cmath>

#include "contact_constants.hpp"
#include "contact_law.hpp"
#include "isa_namespace.hpp"

namespace orowan::kernel {
OROWAN_KERNEL_ISA_BEGIN

// Hertz elastic force k_n xi^{3/2} [N] (sqrt_overlap = sqrt(xi), which the caller has), and its
// potential, the integral of the force over the overlap, U = (2/5) k_n xi^{5/2} [J]: the one
// place of both formulas (pair loop, observables, energy balance).
inline double hertz_elastic_force(double normal_stiffness, double overlap, double sqrt_overlap) {
  return normal_stiffness * overlap * sqrt_overlap;
}
inline double hertz_elastic_energy(double normal_stiffness, double overlap) {
  return 0.4 * normal_stiffness * overlap * overlap * std::sqrt(overlap);
}

// The normal contact of one pair, kept for the tangential sub-model.
struct NormalContact {
  bool touching;
  double nx, ny;           // unit normal from j to i
  double overlap;          // xi [m]
  double sqrt_overlap;     // sqrt(xi)
  double damping;          // eta [kg/s]
  double normal_velocity;  // (v_i - v_j).n = -v_n [m/s]
  double elastic_force;    // k_n xi^{3/2} [N]
  double force;            // F_n [N], positive = repulsive
};

inline NormalContact hertz_tsuji_normal(const ContactConstants& c, const PairInput& k) {
  NormalContact n;
  const double r2 = k.dx * k.dx + k.dy * k.dy;
  const double d2 = c.diameter * c.diameter;
  n.touching = r2 < d2;
  const double r = std::sqrt(n.touching ? r2 : d2);
  const double inverse_r = 1.0 / r;
  n.nx = k.dx * inverse_r;
  n.ny = k.dy * inverse_r;
  n.overlap = c.diameter - r;
  n.sqrt_overlap = std::sqrt(n.overlap);
  n.damping = tsuji_damping(c, n.sqrt_overlap);
  n.normal_velocity = k.dvx * n.nx + k.dvy * n.ny;
  n.elastic_force = hertz_elastic_force(c.normal_stiffness, n.overlap, n.sqrt_overlap);
  n.force = n.elastic_force - n.damping * n.normal_velocity;
  return n;
}

// The normal contact as a law's output: force F_n n, and its parts for the energy balance.
inline PairOutput normal_contact_output(const ContactConstants& c, const NormalContact& n) {
  PairOutput out;
  out.fx = n.force * n.nx;
  out.fy = n.force * n.ny;
  out.overlap = n.overlap;
  out.normal_x = n.nx;
  out.normal_y = n.ny;
  out.elastic_force = n.elastic_force;
  out.damping_force = -n.damping * n.normal_velocity;
  out.elastic_energy = hertz_elastic_energy(c.normal_stiffness, n.overlap);
  return out;
}

struct HertzTsuji {
  static constexpr bool needs_history = false;
  static constexpr bool needs_rotation = false;
  // Correctly rounded square roots and divisions per pair, the processor's slowest operations
  // (bench/divider_floor.hpp): r = sqrt(r^2), 1/r, sqrt(xi) and xi^{1/4} = sqrt(sqrt(xi)).
  static constexpr int square_roots_per_pair = 3;
  static constexpr int divisions_per_pair = 1;
  ContactConstants constants;

  // The frictionless law has no history: `update_history` is ignored, h stays 0.
  PairOutput evaluate(const PairInput& k, bool /*update_history*/ = true) const {
    return normal_contact_output(constants, hertz_tsuji_normal(constants, k));
  }

  // The potential of the elastic force at overlap xi (0 off contact) [J].
  double elastic_energy(double overlap) const {
    return hertz_elastic_energy(constants.normal_stiffness, overlap);
  }
};

static_assert(ContactLaw<HertzTsuji>);

OROWAN_KERNEL_ISA_END
}  // namespace orowan::kernel
