// Block averaging (stats/block_average.hpp) against AR(1) noise, whose standard error of the
// mean is known exactly (tests/reduce/ar1.hpp).

#include "stats/block_average.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "tests/stats/ar1.hpp"

namespace orowan::reduce {
namespace {

using testing::ar1_mean_standard_error;
using testing::ar1_series;

// Uncorrelated noise: the plateau starts at block size 1 and the error is sigma/sqrt(n).
// Reference: the exact SE sigma/sqrt(n) = 1/128 for n = 16384, sigma = 1. Tolerance: 3 times the
// error's own relative uncertainty 1/sqrt(2(n_B - 1)) at the level chosen.
TEST(BlockAverage, WhiteNoiseGivesSigmaOverRootN) {
  std::mt19937_64 random(1);
  const std::vector<double> series = ar1_series(16384, 0.0, 1.0, random);
  const stats::BlockAverage blocks = stats::block_average(series);
  EXPECT_TRUE(blocks.reliable);
  const double exact = 1.0 / 128.0;
  EXPECT_NEAR(blocks.standard_error, exact, 3.0 * blocks.error_of_error + 0.02 * exact);
  EXPECT_NEAR(blocks.mean, 0.0, 4.0 * exact);
  EXPECT_EQ(blocks.sample_count, 16384u);
  EXPECT_EQ(blocks.levels.front().block_size, 1u);
  EXPECT_EQ(blocks.levels.back().block_count, 2u);
}

// A constant series plus AR(1) noise of known variance (phi = 0.9, tau_int = 9.5 samples).
// Over an ensemble of 200 independent series of n = 16384:
//  - the mean of the reported errors equals the exact SE of the mean to 6%: the estimator's own
//    scatter averages to 1/sqrt(2 * 63 * 200) ~ 0.6%, and blocking at B = 256 underestimates
//    the variance by the finite-block term 2 phi / (B (1 - phi)^2) / ((1+phi)/(1-phi)) ~ 3.7%,
//    i.e. ~2% in the error;
//  - the scatter of the 200 means about the true constant equals the exact SE to 20% (the
//    relative uncertainty of a standard deviation from 200 samples is 1/sqrt(400) = 5%);
//  - at least 90% of the means lie within 2 reported errors of the constant (95% expected).
// Naive sigma/sqrt(n) would be wrong by a factor sqrt(19) ~ 4.4.
TEST(BlockAverage, Ar1EnsembleMatchesTheExactStandardError) {
  const std::size_t n = 16384;
  const double phi = 0.9, sigma = 2.5, constant = 7.0;
  const double exact = ar1_mean_standard_error(n, phi, sigma);
  std::mt19937_64 random(2024);
  const int ensemble = 200;
  double sum_error = 0.0, sum_square_deviation = 0.0;
  int within_two = 0;
  for (int k = 0; k < ensemble; ++k) {
    std::vector<double> series = ar1_series(n, phi, sigma, random);
    for (double& value : series) value += constant;
    const stats::BlockAverage blocks = stats::block_average(series);
    ASSERT_TRUE(blocks.reliable);
    EXPECT_GE(blocks.block_size, 64u);  // well beyond tau_int: the plateau, not the rise
    sum_error += blocks.standard_error;
    const double deviation = blocks.mean - constant;
    sum_square_deviation += deviation * deviation;
    if (std::abs(deviation) < 2.0 * blocks.standard_error) ++within_two;
  }
  const double mean_error = sum_error / ensemble;
  const double scatter = std::sqrt(sum_square_deviation / ensemble);
  EXPECT_NEAR(mean_error / exact, 1.0, 0.06);
  EXPECT_NEAR(scatter / exact, 1.0, 0.20);
  EXPECT_GE(within_two, static_cast<int>(0.90 * ensemble));
  // And the naive error is far off: the test can tell correlated from uncorrelated errors.
  EXPECT_GT(exact / (sigma / std::sqrt(static_cast<double>(n))), 4.0);
}

// Too short for a reliable error: 40 samples of phi = 0.95 noise (tau_int = 19.5) never reach
// the plateau criterion with 8 blocks, and the result says so.
TEST(BlockAverage, ShortCorrelatedSeriesIsFlaggedUnreliable) {
  std::mt19937_64 random(7);
  const std::vector<double> series = ar1_series(40, 0.95, 1.0, random);
  const stats::BlockAverage blocks = stats::block_average(series);
  EXPECT_FALSE(blocks.reliable);
  EXPECT_GT(blocks.standard_error, 0.0);
  EXPECT_GE(blocks.block_count, 4u);  // the fallback keeps at least 4 blocks
}

TEST(BlockAverage, ConstantSeriesHasZeroError) {
  const std::vector<double> series(100, 3.25);
  const stats::BlockAverage blocks = stats::block_average(series);
  EXPECT_DOUBLE_EQ(blocks.mean, 3.25);
  EXPECT_DOUBLE_EQ(blocks.standard_error, 0.0);
}

TEST(BlockAverage, RejectsTooFewOrNonFiniteSamples) {
  const std::vector<double> one{1.0};
  EXPECT_THROW(stats::block_average(one), std::invalid_argument);
  const std::vector<double> with_nan{1.0, std::nan(""), 2.0};
  EXPECT_THROW(stats::block_average(with_nan), std::invalid_argument);
}

}  // namespace
}  // namespace orowan::reduce
