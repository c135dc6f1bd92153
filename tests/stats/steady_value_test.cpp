// Steady values over the final window and the delta-method error of a ratio of means
// (stats/steady_value.hpp).

#include "stats/steady_value.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/stats/ar1.hpp"

namespace orowan::reduce {
namespace {

using testing::ar1_mean_standard_error;
using testing::ar1_series;

TEST(SteadyWindow, IsTheFinalFractionRoundedUpAndAtLeastTwo) {
  EXPECT_EQ(stats::steady_window_begin(100, 0.2), 80u);
  EXPECT_EQ(stats::steady_window_begin(101, 0.2), 80u);  // ceil(20.2) = 21 kept
  EXPECT_EQ(stats::steady_window_begin(5, 0.2), 3u);     // ceil(1) = 1 -> at least 2 kept
  EXPECT_EQ(stats::steady_window_begin(10, 1.0), 0u);
  EXPECT_THROW(stats::steady_window_begin(10, 0.0), std::invalid_argument);
  EXPECT_THROW(stats::steady_window_begin(10, 1.5), std::invalid_argument);
}

// A transient (a ramp from 0) over the first 80% and a constant plus AR(1) noise after: the
// steady value over the final 20% is the constant within 4 exact standard errors, untouched by
// the transient (whose mean would pull it down by ~40%).
TEST(SteadyValue, AveragesOnlyTheFinalWindow) {
  std::mt19937_64 random(11);
  const std::size_t n = 40960, window = 8192;
  const double constant = 5.0, phi = 0.8, sigma = 0.5;
  std::vector<double> series = ar1_series(n, phi, sigma, random);
  for (std::size_t t = 0; t < n; ++t)
    series[t] += t < n - window ? constant * static_cast<double>(t) / (n - window) : constant;
  const stats::SteadyValue value = stats::steady_value(series, 0.2);
  const double exact = ar1_mean_standard_error(window, phi, sigma);
  EXPECT_NEAR(value.mean, constant, 4.0 * exact);
  EXPECT_TRUE(value.reliable);
  EXPECT_NEAR(value.error / exact, 1.0, 0.4);  // 3 x 1/sqrt(2 x 31) blocks + bias, see above
}

// mu = -<sigma_xy>/<sigma_yy> with sigma_yy = P + a_t and sigma_xy = -mu0 sigma_yy + b_t, a and b
// independent AR(1) noises. To first order mu_hat - mu0 = -<b>/P: the exact error is
// SE(<b>)/P, independent of a (the fluctuation of sigma_yy moves sigma_xy along with it). The
// reported error must match that over an ensemble of 100 series (to 8%: ~1% scatter of the
// mean error + ~2% blocking bias + second-order terms ~ SE(a)/P), and the scatter of the
// estimates too (to 20%: the uncertainty of a standard deviation from 100 samples is 7%);
// independent propagation, sqrt(SE_b^2 + mu0^2 SE_a^2)/P, would be 3.2 times too large here.
TEST(SteadyRatio, DeltaMethodErrorIncludesTheCorrelationOfNumeratorAndDenominator) {
  std::mt19937_64 random(5);
  const std::size_t n = 16384;
  const double pressure = 1000.0, mu0 = 0.05, phi = 0.85;
  const double sigma_a = 60.0, sigma_b = 1.0;  // mu0 SE_a = 3 SE_b
  const double exact = ar1_mean_standard_error(n, phi, sigma_b) / pressure;
  const int ensemble = 100;
  double sum_error = 0.0, sum_square_deviation = 0.0;
  for (int k = 0; k < ensemble; ++k) {
    const std::vector<double> a = ar1_series(n, phi, sigma_a, random);
    const std::vector<double> b = ar1_series(n, phi, sigma_b, random);
    std::vector<double> sigma_yy(n), sigma_xy(n);
    for (std::size_t t = 0; t < n; ++t) {
      sigma_yy[t] = pressure + a[t];
      sigma_xy[t] = -mu0 * sigma_yy[t] + b[t];
    }
    const stats::SteadyValue ratio = stats::steady_ratio(sigma_xy, sigma_yy, 1.0);
    sum_error += ratio.error;
    const double deviation = -ratio.mean - mu0;
    sum_square_deviation += deviation * deviation;
  }
  EXPECT_NEAR(sum_error / ensemble / exact, 1.0, 0.08);
  EXPECT_NEAR(std::sqrt(sum_square_deviation / ensemble) / exact, 1.0, 0.20);
}

}  // namespace
}  // namespace orowan::reduce
