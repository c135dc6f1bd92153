#pragma once
// Whether a shear run's numbers can be trusted: consistency checks of its recorded series.
//
// Exact to the study's protocol is not the same as right: above the spin bound of stick
// contacts (kernel/stability.hpp) a frictional run completes, its crystal stays intact and its
// virial mu_b is precise, yet its spins ring at the time step and its contacts slide where
// they should stick. Three measures of the steady window, which a valid steady state ties to
// the virial, catch it (docs/reduce.md derives them):
//
//  - wall traction. The top wall feels the shear force F_x that every horizontal layer of
//    contacts carries in a steady state. The mobile particles' virial counts the N_y - 1
//    layers between mobile rows fully and the two layers that touch a wall by half (the wall
//    particle's half of the pair is not mobile), i.e. N_y layers of spacing h = sqrt(3) b / 2,
//    while V = L H d with H = (N_y + 1) h. So in a steady state
//        -<sigma_yx> = -<F_x> / (L d) * N_y / (N_y + 1),
//    and mu_b_wall = -<F_x> / (L d) / <sigma_yy> = (N_y + 1) / N_y * (-<sigma_yx>/<sigma_yy>).
//    wall_mismatch = N_y / (N_y + 1) mu_b_wall + <sigma_yx>/<sigma_yy> is 0 within its error.
//  - stress asymmetry <sigma_xy - sigma_yx>/<sigma_yy>: the antisymmetric stress is the mean
//    contact torque per volume, which a steady state (no mean spin acceleration) balances: 0
//    (exactly 0 at mu_p = 0, where every contact force is central).
//  - rotational share of the kinetic energy: spins ringing at the time step hold a large
//    share; sticking and rolling spheres a small one.
// Beside them, dt / dt_spin (frictional runs): a run above the linear stability bound is
// flagged whatever its measures say.

#include <string>

#include "kernel/material.hpp"
#include "reduce/shear_run.hpp"

namespace orowan::reduce {

// Thresholds of the verdict, set from measurements (docs/reduce.md, "The validity verdict"): on
// the 84 valid demo runs and the 25 audit runs at the stable time step the largest values are
// |wall_mismatch| / |mu_b| = 0.051 (breakdown runs at the fastest rates, whose flow is not steady
// over the window), |stress_asymmetry| / |mu_b| = 1.7e-4 and a rotational share of 0.055; above
// the spin bound the audit measured up to 0.18 (1.2 mu_b), 0.58 (1.9 mu_b) and 0.72.
struct ValidityThresholds {
  double error_multiple = 5.0;       // a measure within this many standard errors passes
  double mismatch_relative = 0.1;    // ... or |wall_mismatch| within this fraction of |mu_b|
  double mismatch_absolute = 2e-4;   // ... or below this (mu_b of the frictionless plateau)
  double asymmetry_relative = 0.01;  // |stress_asymmetry| within this fraction of |mu_b|
  double asymmetry_absolute = 2e-5;  // ... or below this
  double max_rotational_energy_fraction = 0.25;
  double max_time_step_over_spin_bound = 1.0;
};

struct Validity {
  double mu_b_wall = 0.0, mu_b_wall_error = 0.0;  // -<F_x>/(L d)/<sigma_yy>
  double wall_mismatch = 0.0, wall_mismatch_error = 0.0;
  double stress_asymmetry = 0.0, stress_asymmetry_error = 0.0;
  double rotational_energy_fraction = 0.0;  // <E_rot>/<E_kin>
  double time_step_over_spin_bound = 0.0;   // dt / dt_spin (0 for mu_p = 0: no bound)
  bool numerically_valid = false;
  std::string validity_reason;  // "" when valid; else every failed check and by how much
};

// Over the window [begin, end) of the series; mu_b is the run's virial mu_b.
Validity assess_validity(const ShearRun& run, const RecordedSeries& series, std::size_t begin,
                         double mu_b, const kernel::Material& material,
                         const ValidityThresholds& thresholds = {});

}  // namespace orowan::reduce
