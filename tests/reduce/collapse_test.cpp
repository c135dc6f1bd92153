// The collapse quality Q (reduce/collapse.hpp) on constructed data whose answer is known.

#include "reduce/collapse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace orowan::reduce {
namespace {

// A master curve in u = log x: log mu_b = -6 + 0.8 u + 0.15 u^2 + 0.01 u^3.
double master(double x) {
  const double u = std::log(x);
  return -6.0 + 0.8 * u + 0.15 * u * u + 0.01 * u * u * u;
}

struct Constructed {
  std::vector<double> x, other_x, mu_b;
  std::vector<long> group;
};

// Runs at four alphas and 12 rates: mu_b is a function of x alone; the other variable
// x' = x alpha^2 differs from x by an alpha-dependent factor (up to 9), as I differs from v_d/v_s.
Constructed constructed(double noise_sd, std::mt19937_64& random) {
  std::normal_distribution<double> noise(0.0, noise_sd);
  Constructed data;
  for (const double alpha : {0.03, 0.05, 0.07, 0.09})
    for (int k = 0; k < 12; ++k) {
      const double x = 0.01 * std::pow(1.5, k) * (1.0 + 10.0 * alpha);
      data.x.push_back(x);
      data.other_x.push_back(x * alpha * alpha);
      data.mu_b.push_back(std::exp(master(x) + (noise_sd > 0 ? noise(random) : 0.0)));
      data.group.push_back(0);
    }
  return data;
}

// Exactly a cubic of log x: the master curve passes through every run, Q = 0 to rounding.
// The alpha-scrambled variable cannot collapse the same runs: Q' clearly above 0.
TEST(CollapseQuality, PerfectCollapseGivesZeroAndAScrambledVariableDoesNot) {
  std::mt19937_64 random(1);
  const Constructed data = constructed(0.0, random);
  const CollapseQuality exact = collapse_quality(data.x, data.mu_b, data.group);
  ASSERT_TRUE(exact.determined) << exact.reason;
  EXPECT_LT(exact.quality, 1e-9);
  EXPECT_EQ(exact.run_count, 48u);
  const CollapseQuality scrambled = collapse_quality(data.other_x, data.mu_b, data.group);
  ASSERT_TRUE(scrambled.determined);
  EXPECT_GT(scrambled.quality, 0.1);
}

// Noise of sd s about the master curve: the residual sd estimates s (with n - 4 = 44 degrees
// of freedom its relative uncertainty is 1/sqrt(88) = 11%; tolerance 3 x 11%), and
// Q = s / sd(log mu_b).
TEST(CollapseQuality, ResidualScatterIsTheNoiseAboutTheMasterCurve) {
  std::mt19937_64 random(2);
  const double s = 0.1;
  const Constructed data = constructed(s, random);
  const CollapseQuality collapse = collapse_quality(data.x, data.mu_b, data.group);
  ASSERT_TRUE(collapse.determined);
  EXPECT_NEAR(collapse.residual_standard_deviation, s, 0.33 * s);
  double mean = 0.0;
  for (const double mu : data.mu_b) mean += std::log(mu) / data.mu_b.size();
  double variance = 0.0;
  for (const double mu : data.mu_b)
    variance += std::pow(std::log(mu) - mean, 2) / (data.mu_b.size() - 1);
  EXPECT_NEAR(collapse.quality, collapse.residual_standard_deviation / std::sqrt(variance), 1e-12);
}

// A variable unrelated to mu_b explains nothing: Q ~ 1 (the cubic absorbs ~3/n of the
// variance by chance; with n = 400, Q is within 0.05 of 1).
TEST(CollapseQuality, UnrelatedVariableGivesAboutOne) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> x, mu_b;
  std::vector<long> group(400, 0);
  for (int i = 0; i < 400; ++i) {
    x.push_back(std::exp(5.0 * uniform(random)));
    mu_b.push_back(std::exp(3.0 * uniform(random)));
  }
  const CollapseQuality collapse = collapse_quality(x, mu_b, group);
  ASSERT_TRUE(collapse.determined);
  EXPECT_NEAR(collapse.quality, 1.0, 0.05);
}

// Two groups (two mu_p) each exactly on its own curve, offset from each other: within groups
// the collapse is perfect (Q = 0); lumped into one group the offset is unexplained (Q > 0.2).
// A group with too few runs for its curve is skipped and counted.
TEST(CollapseQuality, IsMeasuredWithinGroups) {
  std::mt19937_64 random(4);
  Constructed data = constructed(0.0, random);
  const std::size_t n = data.x.size();
  for (std::size_t i = 0; i < n; ++i) {
    data.x.push_back(data.x[i]);
    data.mu_b.push_back(data.mu_b[i] * std::exp(1.5));
    data.group.push_back(1);
  }
  data.x.push_back(1.0);
  data.mu_b.push_back(1.0);
  data.group.push_back(2);  // a group of one run
  const CollapseQuality grouped = collapse_quality(data.x, data.mu_b, data.group);
  ASSERT_TRUE(grouped.determined);
  EXPECT_LT(grouped.quality, 1e-9);
  EXPECT_EQ(grouped.group_count, 2u);
  EXPECT_EQ(grouped.skipped_runs, 1u);
  const std::vector<long> one_group(data.x.size(), 0);
  EXPECT_GT(collapse_quality(data.x, data.mu_b, one_group).quality, 0.2);
}

TEST(CollapseQuality, NotDeterminedWithoutEnoughDistinctX) {
  const std::vector<double> x(10, 0.5), mu_b(10, 0.01);
  const std::vector<long> group(10, 0);
  const CollapseQuality collapse = collapse_quality(x, mu_b, group);
  EXPECT_FALSE(collapse.determined);
  EXPECT_FALSE(collapse.reason.empty());
  const std::vector<double> negative{-1.0, 1.0};
  const std::vector<double> two{0.1, 0.2};
  const std::vector<long> labels{0, 0};
  EXPECT_THROW(collapse_quality(negative, two, labels), std::invalid_argument);
}

}  // namespace
}  // namespace orowan::reduce
