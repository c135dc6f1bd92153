#pragma once
// Hertz-Mindlin contact with Tsuji damping and a Coulomb cap: LAMMPS
//   pair_style granular, hertz/material E e nu damping tsuji tangential mindlin NULL 1.0 mu_p
// in the plane (positions and velocities in xy, spins about z), sub-models in LAMMPS' order:
// geometry -> normal (hertz_tsuji.hpp) -> damping -> friction limit -> tangential -> torques.
//
// Tangential (per contact history h = accumulated tangential displacement [m]):
//   1. frame update (Luding, Granular Matter 10 (2008) 235, eq. 17): if
//      |h.n| k_t sqrt(xi) > 1e-10 mu_p |F_n|, project h onto the tangent plane and rescale it
//      to its old magnitude;
//   2. h += v_t dt,  v_t = v_ij - (v_ij.n) n - (d/2)(omega_i + omega_j) z x n;
//   3. trial force F*_t = -k_t sqrt(xi) h - eta v_t (the same eta as the normal damping);
//   4. Coulomb cap: if |F*_t| > mu_p |F_n| (|F_n| of the damped total force),
//      F_t = mu_p |F_n| F*_t/|F*_t| and h = -(F_t + eta v_t)/(k_t sqrt(xi));
//   5. torque on both spheres -(d/2 - xi/2) (n x F_t).z.
// Steps 1-2 are skipped in the first force evaluation of a run (LAMMPS `setup`), step 4's reset
// is not. Off contact h = 0.

#include <cmath>

#include "hertz_tsuji.hpp"

namespace orowan::kernel {

struct HertzMindlinTsuji {
  static constexpr bool needs_history = true;
  static constexpr bool needs_rotation = true;
  ContactConstants constants;

  PairForce evaluate(const PairKinematics& k, double& history_x, double& history_y,
                     bool update_history) const {
    const ContactConstants& c = constants;
    const NormalContact n = hertz_tsuji_normal(c, k);
    const double radius = 0.5 * c.diameter;

    // Relative tangential velocity at the contact point (LAMMPS uses the full radii here).
    const double normal_velocity = k.dvx * n.nx + k.dvy * n.ny;
    const double spin = radius * k.spin_sum;
    const double tangential_vx = k.dvx - normal_velocity * n.nx + n.ny * spin;
    const double tangential_vy = k.dvy - normal_velocity * n.ny - n.nx * spin;

    const double critical_force = c.friction * std::fabs(n.force);
    const double spring = c.tangential_stiffness * n.sqrt_overlap;  // k_t sqrt(xi) [N/m]

    double hx = history_x;
    double hy = history_y;
    if (update_history) {
      const double along_normal = hx * n.nx + hy * n.ny;
      const bool rotate_frame = std::fabs(along_normal) * spring > 1e-10 * critical_force;
      const double old_magnitude = std::sqrt(hx * hx + hy * hy);
      const double px = hx - along_normal * n.nx;
      const double py = hy - along_normal * n.ny;
      const double projected_magnitude = std::sqrt(px * px + py * py);
      const double scale =
          projected_magnitude > 0.0 ? old_magnitude / projected_magnitude : 0.0;
      hx = rotate_frame ? px * scale : hx;
      hy = rotate_frame ? py * scale : hy;
      hx += tangential_vx * c.time_step;
      hy += tangential_vy * c.time_step;
    }

    double ftx = -spring * hx - n.damping * tangential_vx;
    double fty = -spring * hy - n.damping * tangential_vy;
    const double trial_magnitude = std::sqrt(ftx * ftx + fty * fty);
    const bool sliding = trial_magnitude > critical_force;
    const bool has_history = hx != 0.0 || hy != 0.0;
    const double cap = critical_force / trial_magnitude;
    const double slip_hx = -(cap * ftx + n.damping * tangential_vx) / spring;
    const double slip_hy = -(cap * fty + n.damping * tangential_vy) / spring;
    hx = sliding && has_history ? slip_hx : hx;
    hy = sliding && has_history ? slip_hy : hy;
    const double force_scale = sliding ? (has_history ? cap : 0.0) : 1.0;
    ftx *= force_scale;
    fty *= force_scale;

    history_x = n.touching ? hx : 0.0;
    history_y = n.touching ? hy : 0.0;
    ftx = n.touching ? ftx : 0.0;
    fty = n.touching ? fty : 0.0;

    const double lever_arm = radius - 0.5 * n.overlap;
    const double torque = -lever_arm * (n.nx * fty - n.ny * ftx);
    return {n.nx * n.force + ftx, n.ny * n.force + fty, torque, n.overlap};
  }
};

}  // namespace orowan::kernel
