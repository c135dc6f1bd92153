// The adaptive stopping rule (engine/farm/stopping_rule.hpp) on synthetic stress series whose
// answer is known in closed form.
//
// Series: sigma_yy = Y0 + a_t, sigma_xy = -mu Y0 + c_t with a, c independent AR(1) noise of the
// same phi (tests/reduce/ar1.hpp). To first order the estimate's linearisation is
// w_t = (c_t + mu a_t) / Y0, itself AR(1) with stationary sd sqrt(sd_c^2 + mu^2 sd_a^2) / Y0,
// so the standard error of mu_b over a window of n records is ar1_mean_standard_error(n, ...)
// (exact for AR(1): Priestley 1981, sec. 5.3). Tolerances: mu_b within 4 standard errors
// (a 6e-5 chance of a false failure per draw); the error estimate, averaged over 32 draws,
// within [0.8, 1.1] of the exact one (one draw's block-averaged error scatters by ~15% with
// the 30-60 blocks of its chosen level, and the plateau criterion stops at blocks a few
// correlation times long, which biases the error low by a few per cent).

#include "engine/farm/stopping_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tests/stats/ar1.hpp"
#include "stats/steady_value.hpp"

namespace orowan::engine {
namespace {

using reduce::testing::ar1_mean_standard_error;
using reduce::testing::ar1_series;

constexpr double normal_stress = 100.0;  // Y0 [Pa]
constexpr double friction = 0.2;         // mu
constexpr double phi = 0.6;              // correlation of consecutive records
constexpr double sd_normal = 2.0;        // sd of a [Pa]
constexpr double sd_shear = 3.0;         // sd of c [Pa]

struct Stresses {
  std::vector<double> sigma_xy, sigma_yy;
};

Stresses stationary(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  Stresses s{ar1_series(n, phi, sd_shear, random), ar1_series(n, phi, sd_normal, random)};
  for (std::size_t t = 0; t < n; ++t) {
    s.sigma_xy[t] += -friction * normal_stress;
    s.sigma_yy[t] += normal_stress;
  }
  return s;
}

// Exact standard error of mu_b over a window of n records (header comment).
double exact_error(std::size_t n) {
  const double sd = std::hypot(sd_shear, friction * sd_normal) / normal_stress;
  return ar1_mean_standard_error(n, phi, sd);
}

AdaptiveStop settings(double target = 0.02) {
  return AdaptiveStop{.target_relative_error = target,
                      .min_strain = 1.0,
                      .check_interval = 10,
                      .window_fraction = 0.5};
}

TEST(StoppingRule, StationarySeriesGivesTheKnownMeanAndError) {
  const std::size_t n = 4000, window = 2000;  // window_fraction 0.5
  const double error = exact_error(window);
  const int draws = 32;
  double error_sum = 0.0;
  int steady = 0;
  for (int draw = 0; draw < draws; ++draw) {
    const Stresses s = stationary(n, 100 + draw);
    const MuBEstimate estimate = estimate_mu_b(s.sigma_xy, s.sigma_yy, 0.5);
    EXPECT_NEAR(estimate.mu_b, friction, 4.0 * error) << draw;
    EXPECT_DOUBLE_EQ(estimate.relative_error, estimate.error / std::abs(estimate.mu_b));
    error_sum += estimate.error;
    steady += estimate.steady ? 1 : 0;
  }
  const double mean_error = error_sum / draws;
  EXPECT_GT(mean_error, 0.8 * error);
  EXPECT_LT(mean_error, 1.1 * error);
  // The drift test at 2 sigma raises a false alarm in ~5% of stationary windows.
  EXPECT_GE(steady, draws - 5);
}

TEST(StoppingRule, IsTheReducersEstimate) {
  // One formula: mu_b and its error are stats::steady_ratio's, bit for bit
  // (reduce/reduced_run.cpp: mu_b = -ratio.mean, mu_b_error = ratio.error).
  const Stresses s = stationary(999, 12);
  for (const double fraction : {0.2, 0.5, 1.0}) {
    const stats::SteadyValue ratio = stats::steady_ratio(s.sigma_xy, s.sigma_yy, fraction);
    const MuBEstimate estimate = estimate_mu_b(s.sigma_xy, s.sigma_yy, fraction);
    EXPECT_EQ(estimate.mu_b, -ratio.mean) << fraction;
    EXPECT_EQ(estimate.error, ratio.error) << fraction;
  }
}

TEST(StoppingRule, DriftingWindowIsNotSteady) {
  // A transient: mu_b relaxes from 0.3 to 0.2 over the run, 0.05 across the window, i.e. 25
  // of its standard errors (exact_error(2000) = 0.002).
  Stresses s = stationary(4000, 13);
  for (std::size_t t = 0; t < s.sigma_xy.size(); ++t) {
    const double mu = 0.3 - 0.1 * static_cast<double>(t) / 4000.0;
    s.sigma_xy[t] += -(mu - friction) * normal_stress;
  }
  const MuBEstimate estimate = estimate_mu_b(s.sigma_xy, s.sigma_yy, 0.5);
  EXPECT_FALSE(estimate.steady);
  EXPECT_LT(estimate.relative_error, 0.05);  // below this target, yet no stop: the mean moves
  EXPECT_FALSE(has_converged(settings(0.05), estimate, 10.0));
}

TEST(StoppingRule, UnconfinedOrShortWindowsAreNotSteady) {
  Stresses s = stationary(4000, 14);
  for (double& value : s.sigma_yy) value -= 2.0 * normal_stress;  // mean sigma_yy = -Y0
  EXPECT_FALSE(estimate_mu_b(s.sigma_xy, s.sigma_yy, 0.5).steady);

  const Stresses few = stationary(40, 15);  // 20 records in the window: halves of 10
  EXPECT_FALSE(estimate_mu_b(few.sigma_xy, few.sigma_yy, 0.5).steady);
  const Stresses one = stationary(1, 16);
  const MuBEstimate none = estimate_mu_b(one.sigma_xy, one.sigma_yy, 0.5);
  EXPECT_TRUE(std::isnan(none.mu_b));
  EXPECT_FALSE(has_converged(settings(), none, 10.0));
}

TEST(StoppingRule, StopsOnlyPastTheMinimumStrainAndBelowTheTarget) {
  MuBEstimate estimate{.mu_b = 0.2, .error = 0.003, .relative_error = 0.015, .steady = true};
  EXPECT_TRUE(has_converged(settings(0.02), estimate, 1.0));
  EXPECT_FALSE(has_converged(settings(0.02), estimate, 0.999));  // min_strain 1
  EXPECT_FALSE(has_converged(settings(0.01), estimate, 5.0));    // above the target
  estimate.steady = false;
  EXPECT_FALSE(has_converged(settings(0.02), estimate, 5.0));
}

TEST(StoppingRule, ChecksAtMultiplesOfTheCheckIntervalBeforeTheLastStep) {
  const AdaptiveStop rule = settings();  // check_interval 10
  EXPECT_TRUE(is_check_step(rule, 10, 100));
  EXPECT_TRUE(is_check_step(rule, 90, 100));
  EXPECT_FALSE(is_check_step(rule, 15, 100));
  EXPECT_FALSE(is_check_step(rule, 100, 100));  // the last step ends the run anyway
}

TEST(StoppingRule, StopsWhereTheExactErrorReachesTheTarget) {
  // The error of the window (half the records) reaches target * mu at
  //   n = 2 * 2 tau_int * sd_w^2 / (target mu)^2  records,
  // about 7300 for target 0.005. Checking every 100 records, a run stops at the first check at
  // which the *estimated* error is below the target; the estimate scatters by ~10-15%, so the
  // first crossing comes early on average (a sequential test stops on a low fluctuation): the
  // mean stop over 16 draws must lie in [0.5, 1.1] of n, each stop in [0.25, 1.5] of n, and
  // each stopped mu_b within 4 exact standard errors of mu.
  const double target = 0.005;
  const AdaptiveStop rule = settings(target);
  const double sd = std::hypot(sd_shear, friction * sd_normal) / normal_stress;
  const double two_tau = (1.0 + phi) / (1.0 - phi);
  const double predicted = 2.0 * two_tau * sd * sd / std::pow(target * friction, 2);
  const int draws = 16;
  double stop_sum = 0.0;
  for (int draw = 0; draw < draws; ++draw) {
    const Stresses s = stationary(static_cast<std::size_t>(2.0 * predicted), 200 + draw);
    std::size_t stopped_at = 0;
    for (std::size_t n = 100; n <= s.sigma_xy.size(); n += 100) {
      const MuBEstimate estimate =
          estimate_mu_b(std::span(s.sigma_xy).first(n), std::span(s.sigma_yy).first(n), 0.5);
      if (has_converged(rule, estimate, /*strain=*/5.0)) {
        stopped_at = n;
        EXPECT_NEAR(estimate.mu_b, friction, 4.0 * exact_error(n / 2)) << draw;
        break;
      }
    }
    ASSERT_GT(stopped_at, 0u) << "draw " << draw << " never stopped; predicted " << predicted;
    const double ratio = static_cast<double>(stopped_at) / predicted;
    EXPECT_GT(ratio, 0.25) << draw;
    EXPECT_LT(ratio, 1.5) << draw;
    stop_sum += ratio;
  }
  EXPECT_GT(stop_sum / draws, 0.5);
  EXPECT_LT(stop_sum / draws, 1.1);
}

}  // namespace
}  // namespace orowan::engine
