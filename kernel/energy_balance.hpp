#pragma once
// Energy balance of the sheared layer: optional diagnostics (Simulation::enable_energy_balance).
// Off, nothing here runs; on, the pair loop runs in its energy mode (pair_loop.hpp: the force
// split of contact_force_split.hpp, one more pass over the listed pairs) and the meter adds a few
// passes over the particles per step (a run takes about twice as long), and the trajectory stays
// bit for bit the same.
//
// Over the interval since the balance was started, the work done on the mobile particles by the
// moving top wall goes into their kinetic energy and the contacts' elastic energy, or is
// dissipated (all terms in J):
//   W_wall = dK + dU_n + dU_t + D_n + D_t + residual
//   W_wall  work of the wall drive: the wall moves at its prescribed velocity v_w (x) against
//           the contact forces on its particles, power -sum_top v_w . F_i (bottom wall: at rest;
//           in relaxation the top wall moves under its mean force, and W_wall is the work it
//           does at the velocity it has);
//   dK      change of sum 1/2 m v^2 + 1/2 I omega^2 over the mobile particles (m, I from
//           material.hpp), at the full-step velocities of velocity Verlet;
//   dU_n    change of the Hertz energy sum (2/5) k_n xi^{5/2} (hertz_tsuji.hpp);
//   D_n     normal Tsuji damping, from its own integrand: minus the work of F_damp = -eta v_n n
//           (hertz_tsuji.hpp), i.e. integral of eta (v_ij.n)^2 dt >= 0;
//   dU_t    change of the stored Mindlin spring energy sum 1/2 k_t sqrt(xi) |h|^2;
//   D_t     tangential dissipation, DEFINED as minus the work of the tangential forces and
//           torques minus dU_t. The tangential force of a pair is what remains of its force
//           after the Hertz and Tsuji normal terms (the Mindlin spring, tangential damping, the
//           Coulomb cap, and the small normal component of an unrotated history), its torque
//           acts on both spheres. Because the Mindlin stiffness k_t sqrt(xi) changes with the
//           overlap, 1/2 k_t sqrt(xi) |h|^2 is not a potential of the spring force: D_t holds
//           the slip and tangential damping losses plus the work 1/2 |h|^2 d(k_t sqrt(xi)) that
//           the changing stiffness exchanges (and the frame rotation of h, which keeps |h|).
//           Frictionless runs have dU_t = D_t = 0 (no tangential terms are computed).
//
// Time discretisation. Velocity Verlet (velocity_verlet.hpp) moves x_{n+1} = x_n + dt v_{n+1/2}
// and evaluates F_{n+1} at x_{n+1} with the half-step velocities v_{n+1/2} (damping, slip). The
// work of every part of the contact force (Hertz, Tsuji, tangential, and the force on the wall)
// over a step is the trapezoid in the force with the midpoint velocity,
//   W_step = dt (F_n + F_{n+1})/2 . v_{n+1/2}   (+ the same for torques and spins),
// since dt v_{n+1/2} is exactly the step's displacement. With this rule the kinetic energy of
// velocity Verlet obeys, per particle,
//   K_{n+1} - K_n = dt (F_n + F_{n+1})/2 . v_{n+1/2} + dt^2/(8 m) (|F_{n+1}|^2 - |F_n|^2),
// the last term telescoping. Summing the pair forces over particles (sum_i F_i . v_i = sum over
// pairs F_ij . (v_i - v_j), the walls' velocities prescribed) makes the balance exact but for
//   residual = -(dU_n + W_hertz) - [sum_mobile dt^2/(8 m) |F|^2 + dt^2/(8 I) T^2] (end - start):
// the trapezoid error of the Hertz work along the discrete path (F = -dU/dr integrated), which
// accumulates, and the bounded Verlet end term; both are O(dt^2). Measured (tests/hard/, dt =
// 8.9e-6 s): |residual| / W_wall = 7e-7 .. 5e-5 for (50,20) crystals at rate 1 and 1.3e-3 for
// the (400,40) crystal at rate 3, each halving of dt dividing it by 3.8 .. 4.5. A residual that
// does not fall so flags a step beyond a stability bound: at e 0.2 with friction, dt exceeds
// the spin bound of stick contacts (stability.hpp), the spins ring at the time step and their
// end term makes the residual 1000 times its value at dt/2.

#include <vector>

#include "contact_force_split.hpp"
#include "particles.hpp"

namespace orowan::kernel {

// The terms since the balance was started [J].
struct EnergyBalance {
  double wall_work = 0.0;                  // W_wall
  double kinetic_change = 0.0;             // dK
  double normal_elastic_change = 0.0;      // dU_n
  double tangential_elastic_change = 0.0;  // dU_t
  double normal_damping = 0.0;             // D_n
  double tangential_dissipation = 0.0;     // D_t
  // Work of the Hertz forces on the particles, W_hertz: -W_hertz is dU_n up to the trapezoid
  // error, the accumulating part of the residual (for the study of the residual only).
  double hertz_work = 0.0;
  long steps = 0;  // steps integrated

  // W_wall - (dK + dU_n + dU_t + D_n + D_t) [J]
  double residual() const {
    return wall_work - (kinetic_change + normal_elastic_change + tangential_elastic_change +
                        normal_damping + tangential_dissipation);
  }
};

// Kinetic energy of the mobile particles, sum 1/2 m v^2 + 1/2 I omega^2 [J].
double mobile_kinetic_energy(const Particles& particles, double mass, double inertia);

// Accumulates the balance step by step (Simulation calls it when the balance is enabled).
class EnergyBalanceMeter {
 public:
  // Starts the balance at the current state: `split` is that of the last evaluation of the
  // forces, `kinetic_energy` K now (full-step velocities).
  void start(double time_step, const ContactForceSplit& split, double kinetic_energy);

  // First half of a step: the last evaluation's forces (`split`, the one given last) with the
  // half-step velocities of `particles` (after the drift and the wall's move, before the new
  // forces).
  void add_work_before_forces(const ContactForceSplit& split, const Particles& particles);

  // Second half: the split of the new forces, evaluated from `particles`' positions and
  // velocities (still the half-step ones: before the final half kick), and their work.
  void add_work_after_forces(const ContactForceSplit& split, const Particles& particles);

  // The terms since start(), with the current kinetic energy K.
  EnergyBalance balance(double kinetic_energy) const;

 private:
  struct StepWork {
    double hertz = 0.0, damping = 0.0, tangential = 0.0, wall = 0.0;  // [J]
  };
  StepWork half_step_work(const ContactForceSplit& split, const Particles& particles) const;
  void add(const StepWork& work);

  double time_step_ = 0.0;                                  // dt [s]
  double normal_elastic_ = 0.0, tangential_elastic_ = 0.0;  // U_n, U_t now [J]
  double start_kinetic_ = 0.0, start_normal_elastic_ = 0.0, start_tangential_elastic_ = 0.0;
  double hertz_work_ = 0.0, damping_work_ = 0.0, tangential_work_ = 0.0;  // by the contacts [J]
  double wall_work_ = 0.0;                                                // by the wall drive [J]
  long steps_ = 0;
};

}  // namespace orowan::kernel
