#pragma once
// AR(1) noise and the exact standard error of its sample mean, for the reducer's tests.
//
// x_t = phi x_{t-1} + eps_t, eps_t ~ N(0, s^2), started from the stationary distribution
// x_0 ~ N(0, sigma^2), sigma^2 = s^2 / (1 - phi^2). Autocorrelation phi^|k|, so the variance of
// the mean of n consecutive values is exactly
//   Var(mean) = (sigma^2 / n) [ (1 + phi)/(1 - phi) - 2 phi (1 - phi^n) / (n (1 - phi)^2) ]
// (sum over the n^2 covariances sigma^2 phi^|i-j|; e.g. Priestley, Spectral Analysis and Time
// Series, 1981, sec. 5.3). For n >> 1/(1-phi) the bracket tends to 2 tau_int = (1+phi)/(1-phi).

#include <cmath>
#include <random>
#include <vector>

namespace orowan::reduce::testing {

inline double ar1_stationary_sd(double phi, double innovation_sd) {
  return innovation_sd / std::sqrt(1.0 - phi * phi);
}

inline double ar1_mean_standard_error(std::size_t n, double phi, double stationary_sd) {
  const double count = static_cast<double>(n);
  const double bracket = (1.0 + phi) / (1.0 - phi) - 2.0 * phi * (1.0 - std::pow(phi, count)) /
                                                         (count * (1.0 - phi) * (1.0 - phi));
  return stationary_sd * std::sqrt(bracket / count);
}

inline std::vector<double> ar1_series(std::size_t n, double phi, double stationary_sd,
                                      std::mt19937_64& random) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const double innovation_sd = stationary_sd * std::sqrt(1.0 - phi * phi);
  std::vector<double> series(n);
  double value = stationary_sd * normal(random);
  for (std::size_t t = 0; t < n; ++t) {
    if (t > 0) value = phi * value + innovation_sd * normal(random);
    series[t] = value;
  }
  return series;
}

}  // namespace orowan::reduce::testing
