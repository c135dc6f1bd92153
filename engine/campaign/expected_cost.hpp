#pragma once
// Expected cost of an adaptive shear run: the steps it takes before the stopping rule
// (protocol.adaptive_stop, engine/farm/stopping_rule.hpp) is expected to end it.
//
// PlannedRun::estimated_cost stays the upper bound (every run at full length; the scheduler
// orders runs by it). This is the planner's second number, what a campaign is likely to cost.
//
// A run cannot stop before all of
//   (a) its strain reaches min_strain:       steps >= min_strain / (shear_rate dt),
//   (b) the final window_fraction of its series holds 2 x 16 records, the fewest for which the
//       drift test calls the window steady (minimum_half_window, stopping_rule.cpp): the
//       first record count R with ceil(window_fraction R) >= 32 (stats::steady_window_begin),
//       steps >= R record_interval,
//   (c) and it stops only at a check step, a multiple of check_interval.
// Past those, its mu_b must be known, which this model takes as the window spanning at least
// `window_dislocation_passes` = P passes of the dislocation (a pass every
// t_pass = b / (H shear_rate), engine/campaign/dislocation_speeds.hpp): the window lasts
// window_fraction of the run, so
//   (d) steps >= P / window_fraction x t_pass / dt.
// In strain, (d) is P x 2 / (sqrt(3) (N_y + 1)) / window_fraction: the same for every rate at a
// given N_y, so it binds where min_strain and the record count do not.
//   expected steps = min(shear_steps, first check step >= max(a, b, d)).
// Relaxations and fixed-length shear runs take their full length.
//
// Calibration of P (2026-12, on the measured stop steps of the 10 shear runs of
// campaigns/adaptive.yaml: (50,20), alpha 0.05, rates 0.5 ... 10 /s, mu_p 0 and 0.1, target
// 2%, min_strain 2, window 0.5; bench/adaptive_stopping.md, section "Target 2%", not rerun):
// P minimises the rms of log(predicted / measured stop steps) over the 10 runs. The minimum
// is flat (rms 0.58 ... 0.60 for P = 19.5 ... 30, stepping with the check rounding); P = 25
// lies in it and predicts the total particle-steps of the 10 runs to 4% (0.957 of measured).
// At P = 25 the predicted / measured ratio per run is
//   rate       0.5   0.5   1     1     2     2     5     5     10    10
//   mu_p       0     0.1   0     0.1   0     0.1   0     0.1   0     0.1
//   ratio      1.40  1.40  1.40  1.40  1.38  0.21  0.54  1.00  1.00  1.00
// min 0.21, max 1.40, rms of log ratio 0.58 (a factor of 1.8 either way per run).
// What limits it: in those runs the 2% target never bound (their relative errors are 1e-5 ...
// 1e-3 at strain 2); they stopped at the first check past (a)-(c) whose window was steady, and
// the drift test held two runs for longer (2 /s mu_p 0.1 to strain 13.9, 5 /s mu_p 0 to 8.68),
// which no smooth rule in the rate predicts. So P stands for "the window is steady", not for
// the target, which the model leaves out (a tight target stops later: the same runs at 2e-4
// took 1.8x the steps, bench/adaptive_stopping.md), and it is calibrated at one size (N_y 20)
// and assumed to carry over, in passes, to others (untested).

#include "engine/campaign/cost_model.hpp"

namespace orowan::engine {

struct PlannedRun;

// P [dislocation passes] the final window of an adaptive run spans before it can stop.
inline constexpr double window_dislocation_passes = 25.0;

// Predicted / measured stop steps of the model at P above, over the 10 runs of
// campaigns/adaptive.yaml (tests/campaign/expected_cost_test.cpp checks these stay true).
struct StopModelError {
  double min_ratio = 0.0;
  double max_ratio = 0.0;
  double rms_log_ratio = 0.0;  // sqrt(mean(log(predicted / measured)^2))
};
inline constexpr StopModelError stop_model_error{
    .min_ratio = 0.21, .max_ratio = 1.40, .rms_log_ratio = 0.58};

// The first step at which the stopping rule may fire, (a)-(c) above; shear_steps if none
// before it. Throws std::invalid_argument for a run without adaptive_stop.
long earliest_stop_step(const PlannedRun& run);

// Steps the run is expected to take, (a)-(d) above; `steps` for relaxations and fixed-length
// shear runs. Never more than `steps`.
long expected_steps(const PlannedRun& run);

// core-seconds of expected_steps(run) steps; never more than estimated_core_seconds(run).
double expected_core_seconds(const PlannedRun& run,
                             const KernelSpeed& speed = calibrated_kernel_speed());

}  // namespace orowan::engine
