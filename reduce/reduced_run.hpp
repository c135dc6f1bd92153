#pragma once
// The steady values of one shear run and the quantities the study derives from them.
//
// Definitions (docs/reduce.md):
//   steady value X, error dX   mean over the final `window_fraction` of the series, block
//                              averaged standard error (steady_value.hpp)
//   mu_b = -<sigma_xy>/<sigma_yy>   bulk friction; error by the delta method on the series
//   I    = shear_rate d / sqrt(<sigma_yy>/rho),  dI = I dsigma_yy / (2 sigma_yy)
//   v_d/v_s, kappa(e)          parameters of the run (exact)
//   N(6-Z) alpha^{3/2}         error = alpha^{3/2} d[N(6-Z)]
//   single_dislocation         N(6-Z) alpha^{3/2} <= regime_threshold

#include <cstdint>
#include <string>

#include "kernel/material.hpp"
#include "reduce/dislocation_glide.hpp"
#include "reduce/shear_run.hpp"
#include "reduce/validity.hpp"
#include "stats/steady_value.hpp"

namespace orowan::reduce {

struct ReductionSettings {
  double window_fraction = 0.2;   // final fraction of the recorded series averaged
  double regime_threshold = 0.5;  // single dislocation: N(6-Z) alpha^{3/2} <= threshold
  ValidityThresholds validity;
  RegimeThresholds regime;
};

struct ReducedRun {
  std::string id;
  std::int64_t run_row = 0;
  std::int64_t cells_x = 0, rows = 0;
  double alpha = 0.0, shear_rate = 0.0, friction = 0.0, restitution = 0.0;
  std::int64_t mobile_count = 0;

  std::int64_t records = 0;         // recorded values in the series
  std::int64_t window_records = 0;  // of which averaged
  double window_fraction = 0.0;     // the final fraction of the series averaged (--window)
  double window_start_strain = 0.0;

  // Steady values: mean, standard error, block size and reliability (steady_value.hpp).
  stats::SteadyValue sigma_xx;              // [Pa]
  stats::SteadyValue sigma_yy;              // [Pa]
  stats::SteadyValue sigma_xy;              // [Pa]
  stats::SteadyValue mu_b;                  // -<sigma_xy>/<sigma_yy>; NaN when not confined
  stats::SteadyValue coordination_deficit;  // N (6 - Z)
  double scaled_deficit = 0.0, scaled_deficit_error = 0.0;  // N (6 - Z) alpha^{3/2}
  double inertial_number = 0.0, inertial_number_error = 0.0;
  double dislocation_speed = 0.0;  // v_d [m/s]
  double sound_speed = 0.0;        // v_s [m/s]
  double velocity_ratio = 0.0;     // v_d / v_s
  double kappa = 0.0;              // Tsuji kappa(e)
  bool single_dislocation = false;
  bool errors_reliable = false;  // every block-averaged error above is reliable
  double time_step = 0.0;        // [s]

  // The validity verdict (validity.hpp).
  double mu_b_wall = 0.0, mu_b_wall_error = 0.0;
  double wall_mismatch = 0.0, wall_mismatch_error = 0.0;
  double stress_asymmetry = 0.0, stress_asymmetry_error = 0.0;
  double rotational_energy_fraction = 0.0;
  double time_step_over_spin_bound = 0.0;
  bool numerically_valid = false;
  std::string validity_reason;

  // The measured dislocation (dislocation_glide.hpp).
  double v_d_measured = 0.0, v_d_measured_error = 0.0;
  double v_d_measured_over_orowan = 0.0, v_d_measured_over_orowan_error = 0.0;
  double dislocations = 0.0;
  double passes = 0.0;
  bool measured_single_dislocation = false;

  // Set by the fits (reduction.hpp), not by reduce_run:
  bool fit_candidate = false;  // numerically valid, or every run with --include-invalid
  bool in_regime = false;      // single-dislocation by the regime source the fits use
  bool in_plateau_fit = false;
  bool in_empirical_fit = false;
  double empirical_mu_b = 0.0;       // the fitted empirical model at this run's parameters
  double empirical_rate_term = 0.0;  // its rate part c_0 kappa alpha^{1/2} x + c_1 x^3
};

// Throws std::invalid_argument if the series has fewer than 2 records or non-finite values.
// A run whose steady sigma_yy is not positive (the crystal lost its confinement) gets NaN for
// mu_b and I and is never in the single-dislocation regime.
ReducedRun reduce_run(const ShearRun& run, const RecordedSeries& series,
                      const kernel::Material& material, const ReductionSettings& settings);

}  // namespace orowan::reduce
