#include "reduce/dislocation_glide.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "stats/steady_value.hpp"

namespace orowan::reduce {

DislocationGlide measure_glide(const ShearRun& run, const RecordedSeries& series, std::size_t begin,
                               const RegimeThresholds& thresholds) {
  DislocationGlide glide;
  const double nan = std::nan("");
  const double wall_speed = run.shear_rate * run.height;  // v_w [m/s]
  // Records of the window with a core (t = strain / shear_rate).
  std::vector<double> time, x, counts;
  const bool recorded = series.core_x().size() == series.strain().size() &&
                        series.dislocation_count().size() == series.strain().size();
  for (std::size_t k = begin; recorded && k < series.core_x().size(); ++k) {
    counts.push_back(series.dislocation_count()[k]);
    if (!std::isfinite(series.core_x()[k])) continue;
    time.push_back(series.strain()[k] / run.shear_rate);
    x.push_back(series.core_x()[k]);
  }
  if (!counts.empty() &&
      std::all_of(counts.begin(), counts.end(), [](double c) { return std::isfinite(c); })) {
    std::nth_element(counts.begin(), counts.begin() + counts.size() / 2, counts.end());
    glide.dislocations = counts[counts.size() / 2];
  } else {
    glide.dislocations = nan;
  }
  if (x.size() < 3) {
    glide.v_d_measured = glide.v_d_measured_error = nan;
    glide.v_d_measured_over_orowan = glide.v_d_measured_over_orowan_error = nan;
    glide.passes = nan;
    return glide;
  }

  // Least-squares slope of x(t).
  const double n = static_cast<double>(x.size());
  double mean_t = 0.0, mean_x = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mean_t += time[k] / n;
    mean_x += x[k] / n;
  }
  double stt = 0.0, stx = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    stt += (time[k] - mean_t) * (time[k] - mean_t);
    stx += (time[k] - mean_t) * (x[k] - mean_x);
  }
  const double lab_velocity = stx / stt;
  std::vector<double> velocity(x.size() - 1);
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    velocity[k] = (x[k + 1] - x[k]) / (time[k + 1] - time[k]);
  }
  const stats::SteadyValue increments = stats::steady_value(velocity, 1.0);

  glide.v_d_measured = lab_velocity - wall_speed;
  glide.v_d_measured_error = increments.error;
  glide.v_d_measured_over_orowan = std::abs(glide.v_d_measured) / run.dislocation_speed;
  glide.v_d_measured_over_orowan_error = increments.error / run.dislocation_speed;

  // Passes over the whole series, relative to the upper half.
  double first_x = nan, first_t = nan, last_x = nan, last_t = nan;
  for (std::size_t k = 0; recorded && k < series.core_x().size(); ++k) {
    if (!std::isfinite(series.core_x()[k])) continue;
    const double t = series.strain()[k] / run.shear_rate;
    if (std::isnan(first_x)) {
      first_x = series.core_x()[k];
      first_t = t;
    }
    last_x = series.core_x()[k];
    last_t = t;
  }
  glide.passes = (last_x - first_x - wall_speed * (last_t - first_t)) / run.length;

  const double tolerance = std::max(
      thresholds.error_multiple * glide.v_d_measured_over_orowan_error, thresholds.ratio_tolerance);
  glide.measured_single_dislocation =
      glide.dislocations == 1.0 && std::abs(glide.v_d_measured_over_orowan - 1.0) <= tolerance;
  return glide;
}

}  // namespace orowan::reduce
