#pragma once
// The arithmetic of the speed-against-error report: steady values of a shear run, their
// deviation from the reference run in units of the statistical error, and how the error of
// mu_b falls with the length of the run.
//
// Steady values and their block-averaged errors are those of the reducer
// (stats/steady_value.hpp): mean over the final fraction of the recorded series,
// mu_b = -<sigma_xy>/<sigma_yy> with the delta-method error of the ratio.

#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "stats/bulk_friction.hpp"
#include "stats/linear_least_squares.hpp"
#include "stats/steady_value.hpp"
#include "store/recorded_series.hpp"

namespace orowan::bench {

using store::RecordedSeries;  // the recorded series of one shear run

struct SteadyValues {
  stats::SteadyValue stress_ratio;  // mu_b
  stats::SteadyValue sigma_yy;
  stats::SteadyValue coordination_deficit;
  double window_strain = 0.0;  // strain the window spans
  std::size_t window_records = 0;
};

// Number of leading records with strain <= `strain` (a run's first `strain`; records of a
// longer run at the same spacing, so its prefix is the run a shorter one would have recorded).
inline std::size_t records_up_to(const RecordedSeries& series, double strain) {
  std::size_t count = 0;
  while (count < series.size() && series.strain()[count] <= strain * (1.0 + 1e-9)) ++count;
  return count;
}

// Steady values over the final `fraction` of the first `records` records (at least 2).
inline SteadyValues steady_values(const RecordedSeries& series, std::size_t records,
                                  double fraction) {
  const auto first = [records](const std::vector<double>& values) {
    return std::span<const double>(values.data(), records);
  };
  SteadyValues values;
  values.stress_ratio =
      stats::steady_bulk_friction(first(series.sigma_xy()), first(series.sigma_yy()), fraction);
  values.sigma_yy = stats::steady_value(first(series.sigma_yy()), fraction);
  values.coordination_deficit = stats::steady_value(first(series.coordination_deficit()), fraction);
  const std::size_t begin = stats::steady_window_begin(records, fraction);
  values.window_records = records - begin;
  // The window averages records begin .. records-1, each standing for the strain since the
  // one before it.
  const double before = begin > 0 ? series.strain()[begin - 1] : 0.0;
  values.window_strain = series.strain()[records - 1] - before;
  return values;
}

// (x - x_ref) / sqrt(err^2 + err_ref^2): the difference of two estimates in units of the
// standard error of the difference if they are independent. Runs at different time steps
// start from the same relaxed crystal; where the dynamics is chaotic they decorrelate long
// before the final window and the errors add in quadrature; where it is regular (a smoothly
// gliding dislocation) they stay correlated, their difference scatters less than this, and
// |deviation| understates how significant a difference is. Returns 0 for identical values
// with zero errors, +-inf for different ones.
inline double deviation_in_errors(const stats::SteadyValue& value,
                                  const stats::SteadyValue& reference) {
  const double difference = value.mean - reference.mean;
  const double combined = std::hypot(value.error, reference.error);
  if (combined > 0.0) return difference / combined;
  if (difference == 0.0) return 0.0;
  return std::copysign(std::numeric_limits<double>::infinity(), difference);
}

// A power law error = a L^p fitted by least squares on (log L, log error).
struct PowerLaw {
  double exponent = std::numeric_limits<double>::quiet_NaN();
  double exponent_error = std::numeric_limits<double>::quiet_NaN();  // NaN with 2 points
  double prefactor = std::numeric_limits<double>::quiet_NaN();
  std::size_t points = 0;

  double at(double length) const { return prefactor * std::pow(length, exponent); }
};

// Unweighted fit (every point's error is itself uncertain by the same relative amount,
// ~1/sqrt(2 (blocks - 1)), so equal weights in log space). Points with a non-positive length
// or error are left out; fewer than 2 usable points give a NaN law.
inline PowerLaw fit_power_law(std::span<const double> lengths, std::span<const double> errors) {
  std::vector<double> log_length, log_error;
  for (std::size_t i = 0; i < lengths.size() && i < errors.size(); ++i) {
    if (lengths[i] > 0.0 && errors[i] > 0.0 && std::isfinite(errors[i])) {
      log_length.push_back(std::log(lengths[i]));
      log_error.push_back(std::log(errors[i]));
    }
  }
  PowerLaw law;
  law.points = log_length.size();
  if (law.points < 2) return law;
  const auto n = static_cast<Eigen::Index>(law.points);
  Eigen::MatrixXd design(n, 2);
  Eigen::VectorXd values(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    design(i, 0) = 1.0;
    design(i, 1) = log_length[static_cast<std::size_t>(i)];
    values(i) = log_error[static_cast<std::size_t>(i)];
  }
  const stats::LinearFit fit =
      stats::linear_least_squares(design, values, Eigen::VectorXd::Ones(n));
  law.prefactor = std::exp(fit.parameters(0));
  law.exponent = fit.parameters(1);
  law.exponent_error = fit.errors(1);
  return law;
}

// Strain a run needs for a relative error `target` of mu_b, extrapolated from an error
// `error` measured over a run of `strain` by the 1/sqrt(strain) law of independent blocks
// (the measured exponent of the run-length study tests that law).
inline double strain_for_relative_error(double strain, double error, double mean, double target) {
  const double relative = error / std::fabs(mean);
  return strain * (relative / target) * (relative / target);
}

// One row of the run-length study: mu_b over the final `fraction` of a run of `run_strain`.
struct RunLengthPoint {
  double run_strain = 0.0;
  double window_fraction = 0.0;
  SteadyValues steady;
};

// The first L, L/2, ..., L/2^halvings of a run (L its last recorded strain), each with the
// final-window steady values at every fraction of `fractions`. Prefixes with fewer than 4
// records are skipped.
inline std::vector<RunLengthPoint> run_length_study(const RecordedSeries& series, int halvings,
                                                    std::span<const double> fractions) {
  std::vector<RunLengthPoint> points;
  if (series.size() < 4) return points;
  const double full = series.strain().back();
  for (int k = halvings; k >= 0; --k) {
    const double strain = full / std::pow(2.0, k);
    const std::size_t records = records_up_to(series, strain);
    if (records < 4) continue;
    for (const double fraction : fractions)
      points.push_back(
          {series.strain()[records - 1], fraction, steady_values(series, records, fraction)});
  }
  return points;
}

// The power law of the mu_b error against run strain over the points of one window fraction.
inline PowerLaw error_against_strain(std::span<const RunLengthPoint> points, double fraction) {
  std::vector<double> lengths, errors;
  for (const RunLengthPoint& point : points) {
    if (point.window_fraction != fraction) continue;
    lengths.push_back(point.run_strain);
    errors.push_back(point.steady.stress_ratio.error);
  }
  return fit_power_law(lengths, errors);
}

}  // namespace orowan::bench
