#pragma once
// When an adaptive shear run (protocol.adaptive_stop, engine/campaign/campaign.hpp) has its
// answer: the stopping rule, a pure function of the recorded series, so that a run resumed
// from a checkpoint (which carries the series) stops at exactly the step the uninterrupted run
// stops at, whatever the number of ranks.
//
// The estimate is the reducer's, from the same functions (stats/steady_value.hpp): mu_b =
// -sigma_xy / sigma_yy as the ratio of the means over the final window_fraction of the
// series, its standard error by block averaging the delta-method linearisation of the ratio.
// A run stops at a check step (a multiple of check_interval) when
//   - its recorded strain has reached min_strain,
//   - the window is steady: confined (mean sigma_yy > 0), its block-averaging plateau found
//     with enough blocks (BlockAverage::reliable), and the mu_b of the window's two halves
//     agree within steady_drift_sigmas of their combined standard error (a transient still
//     drifting through the window fails this), and
//   - error / |mu_b| <= target_relative_error.

#include <limits>
#include <span>

#include "engine/campaign/campaign.hpp"
#include "engine/store/recorded_series.hpp"

namespace orowan::engine {

// Half-window means of a stationary series differ by more than 2 combined standard errors in
// about 5% of the checks (Gaussian tails); such a false alarm only delays the stop to a
// later check.
inline constexpr double steady_drift_sigmas = 2.0;

struct MuBEstimate {
  double mu_b = std::numeric_limits<double>::quiet_NaN();
  double error = std::numeric_limits<double>::quiet_NaN();           // standard error of mu_b
  double relative_error = std::numeric_limits<double>::quiet_NaN();  // error / |mu_b|
  bool steady = false;  // see the header comment; false if too few records to tell
};

// The estimate from the recorded shear and normal stress series (equal lengths).
MuBEstimate estimate_mu_b(std::span<const double> sigma_xy, std::span<const double> sigma_yy,
                          double window_fraction);
MuBEstimate estimate_mu_b(const RecordedSeries& series, double window_fraction);

// Whether `step` of a shear run of `planned_steps` is one at which the rule is evaluated.
bool is_check_step(const AdaptiveStop& settings, long step, long planned_steps);

// Whether a run whose last record is at `strain`, with this estimate, stops.
bool has_converged(const AdaptiveStop& settings, const MuBEstimate& estimate, double strain);

}  // namespace orowan::engine
