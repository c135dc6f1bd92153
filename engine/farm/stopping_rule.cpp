#include "engine/farm/stopping_rule.hpp"

#include <cmath>
#include <cstddef>

#include "stats/bulk_friction.hpp"
#include "stats/steady_value.hpp"

namespace orowan::engine {
namespace {

// Column index of an observable in RecordedSeries (store_layout::observables order).
std::size_t column_of(std::string_view name) {
  for (std::size_t k = 0; k < observable_count; ++k) {
    if (store_layout::observables[k] == name) return k;
  }
  return observable_count;
}

// Fewest records per half-window for the drift test: block averaging a half needs a few
// levels (stats/block_average.hpp); below this the window is not called steady.
constexpr std::size_t minimum_half_window = 16;

}  // namespace

MuBEstimate estimate_mu_b(std::span<const double> sigma_xy, std::span<const double> sigma_yy,
                          double window_fraction) {
  MuBEstimate estimate;
  const std::size_t length = sigma_yy.size();
  const std::size_t begin = stats::steady_window_begin(length, window_fraction);
  const std::size_t window = length - begin;
  if (window < 2) return estimate;
  const std::span<const double> xy = sigma_xy.subspan(begin), yy = sigma_yy.subspan(begin);

  // The reducer's mu_b and its error (reduce/reduced_run.cpp): the ratio over the window.
  const stats::SteadyValue ratio = stats::steady_bulk_friction(xy, yy, /*fraction=*/1.0);
  estimate.mu_b = ratio.mean;
  estimate.error = ratio.error;
  estimate.relative_error = ratio.error / std::abs(estimate.mu_b);
  if (window < 2 * minimum_half_window) return estimate;

  const stats::SteadyValue normal = stats::steady_value(yy, /*fraction=*/1.0);
  const std::size_t half = window / 2;
  const stats::SteadyValue first =
      stats::steady_bulk_friction(xy.first(half), yy.first(half), /*fraction=*/1.0);
  const stats::SteadyValue second =
      stats::steady_bulk_friction(xy.last(window - half), yy.last(window - half), /*fraction=*/1.0);
  const double drift = std::abs(first.mean - second.mean);
  const double drift_error = std::hypot(first.error, second.error);
  estimate.steady =
      normal.mean > 0.0 && ratio.reliable && drift <= steady_drift_sigmas * drift_error;
  return estimate;
}

MuBEstimate estimate_mu_b(const RecordedSeries& series, double window_fraction) {
  return estimate_mu_b(series.columns[column_of("sigma_xy")], series.columns[column_of("sigma_yy")],
                       window_fraction);
}

bool is_check_step(const AdaptiveStop& settings, long step, long planned_steps) {
  return step < planned_steps && step % settings.check_interval == 0;
}

bool has_converged(const AdaptiveStop& settings, const MuBEstimate& estimate, double strain) {
  return strain >= settings.min_strain && estimate.steady &&
         estimate.relative_error <= settings.target_relative_error;
}

}  // namespace orowan::engine
