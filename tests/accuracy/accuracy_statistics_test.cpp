// The statistics of the speed-against-error report (bench/accuracy_statistics.hpp).
//
// References: arithmetic done by hand for the deviation and the extrapolated run length; an
// exact power law for the fit; for the run-length study, a constructed shear series whose
// stress ratio is mu_0 plus AR(1) noise of known variance over a constant sigma_yy, so that
// the exact standard error of every window's mean is known in closed form (tests/reduce/ar1.hpp)
// and falls as window^-1/2 once the window is much longer than the correlation time.

#include "bench/accuracy_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "tests/stats/ar1.hpp"

namespace orowan::bench {
namespace {

stats::SteadyValue value(double mean, double error) {
  stats::SteadyValue v;
  v.mean = mean;
  v.error = error;
  return v;
}

TEST(DeviationInErrors, IsTheDifferenceOverTheQuadratureSumOfBothErrors) {
  // (1.3 - 1.0) / sqrt(0.03^2 + 0.04^2) = 0.3 / 0.05 = 6.
  EXPECT_NEAR(deviation_in_errors(value(1.3, 0.03), value(1.0, 0.04)), 6.0, 1e-12);
  EXPECT_NEAR(deviation_in_errors(value(1.0, 0.04), value(1.3, 0.03)), -6.0, 1e-12);
  EXPECT_EQ(deviation_in_errors(value(2.0, 0.0), value(2.0, 0.0)), 0.0);
  EXPECT_EQ(deviation_in_errors(value(2.5, 0.0), value(2.0, 0.0)),
            std::numeric_limits<double>::infinity());
}

TEST(PowerLawFit, RecoversAnExactPowerLawAndSkipsUnusablePoints) {
  const std::vector<double> lengths = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, -1.0};
  std::vector<double> errors;
  for (const double length : lengths) errors.push_back(0.7 * std::pow(std::fabs(length), -0.5));
  errors[5] = 0.0;  // a zero error (a constant series) carries no information about the law
  const PowerLaw law = fit_power_law(lengths, errors);
  EXPECT_EQ(law.points, 5u);
  EXPECT_NEAR(law.exponent, -0.5, 1e-12);
  EXPECT_NEAR(law.prefactor, 0.7, 1e-12);
  EXPECT_NEAR(law.exponent_error, 0.0, 1e-10);  // no scatter about an exact law
  EXPECT_NEAR(law.at(16.0), 0.7 / 4.0, 1e-12);
  EXPECT_TRUE(
      std::isnan(fit_power_law(std::vector<double>{1.0}, std::vector<double>{1.0}).exponent));
}

TEST(StrainForRelativeError, FollowsTheInverseSquareRootLaw) {
  // 0.001 / 0.025 = 4% over a strain of 3: 2% needs (4/2)^2 = 4 times the strain.
  EXPECT_NEAR(strain_for_relative_error(3.0, 0.001, 0.025, 0.02), 12.0, 1e-12);
  EXPECT_NEAR(strain_for_relative_error(3.0, 0.001, -0.025, 0.04), 3.0, 1e-12);
}

// A run recorded every 1e-3 of strain: mu_b(t) = mu_0 + AR(1) noise, sigma_yy = P.
struct ConstructedRun {
  static constexpr double record_strain = 1e-3;
  static constexpr double mu0 = 0.03, pressure = 1000.0, phi = 0.5, noise_sd = 0.004;
  RecordedSeries series;

  explicit ConstructedRun(std::size_t records, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    const std::vector<double> noise = reduce::testing::ar1_series(records, phi, noise_sd, random);
    for (std::size_t t = 0; t < records; ++t) {
      series.strain().push_back(record_strain * static_cast<double>(t + 1));
      series.sigma_yy().push_back(pressure);
      series.sigma_xy().push_back(-pressure * (mu0 + noise[t]));
      series.coordination_deficit().push_back(15.0 + 10.0 * noise[t]);
    }
  }
};

TEST(RecordsUpTo, CountsTheRecordsOfTheFirstStrain) {
  const ConstructedRun run(100, 1);
  EXPECT_EQ(records_up_to(run.series, 0.0105), 10u);
  EXPECT_EQ(records_up_to(run.series, 0.010), 10u);  // the record at exactly 0.01 belongs to it
  EXPECT_EQ(records_up_to(run.series, 0.0), 0u);
  EXPECT_EQ(records_up_to(run.series, 5.0), 100u);
}

// Windows of the study: ceil(fraction x records) records, spanning that many record spacings;
// every error within 35% of the exact AR(1) standard error of its window (the chosen blocking
// level keeps >= 25 blocks here, so the estimate scatters by <= 1/sqrt(48) = 14%, plus a
// blocking bias of a few per cent at 2 tau_int = 3 records), every mean within 4 exact errors
// of mu_0.
TEST(RunLengthStudy, WindowsAndErrorsOfEveryPrefixMatchTheExactAr1Values) {
  const std::size_t records = 65536;
  const ConstructedRun run(records, 7);
  const double fractions[] = {0.2, 0.5};
  const std::vector<RunLengthPoint> points = run_length_study(run.series, 4, fractions);
  ASSERT_EQ(points.size(), 10u);  // L/16, L/8, L/4, L/2, L at both fractions
  for (std::size_t i = 0; i < points.size(); ++i) {
    const RunLengthPoint& p = points[i];
    const std::size_t prefix = records >> (4 - i / 2);
    EXPECT_EQ(p.window_fraction, fractions[i % 2]);
    EXPECT_NEAR(p.run_strain, ConstructedRun::record_strain * static_cast<double>(prefix), 1e-9);
    const auto window = static_cast<std::size_t>(std::ceil(p.window_fraction * prefix));
    EXPECT_EQ(p.steady.window_records, window);
    EXPECT_NEAR(p.steady.window_strain, ConstructedRun::record_strain * window, 1e-9);
    const double exact = reduce::testing::ar1_mean_standard_error(window, ConstructedRun::phi,
                                                                  ConstructedRun::noise_sd);
    const stats::SteadyValue& mu = p.steady.stress_ratio;
    EXPECT_TRUE(mu.reliable) << "prefix " << prefix;
    EXPECT_NEAR(mu.error / exact, 1.0, 0.35) << "prefix " << prefix << " window " << window;
    EXPECT_NEAR(mu.mean, ConstructedRun::mu0, 4.0 * exact);
    EXPECT_NEAR(p.steady.sigma_yy.mean, ConstructedRun::pressure, 1e-9);
    EXPECT_NEAR(p.steady.coordination_deficit.error / (10.0 * exact), 1.0, 0.35);
  }
}

// Fitted over L/16 .. L (a factor 16), the exponent of the 20% windows is -1/2 to within 0.15:
// each log-error scatters by <= 14% (see above), which over 5 points spread by sd(log L) ~ 1
// gives a slope uncertainty ~0.07; 0.15 is ~2 of those plus the bias of the short windows.
TEST(RunLengthStudy, ErrorFallsAsTheInverseSquareRootOfTheStrain) {
  const ConstructedRun run(65536, 3);
  const double fractions[] = {0.2, 0.5};
  const std::vector<RunLengthPoint> points = run_length_study(run.series, 4, fractions);
  for (const double fraction : fractions) {
    const PowerLaw law = error_against_strain(points, fraction);
    EXPECT_EQ(law.points, 5u);
    EXPECT_NEAR(law.exponent, -0.5, 0.15) << "window " << fraction;
    EXPECT_TRUE(std::isfinite(law.exponent_error));
  }
  // The 50% window of the full run averages 2.5 times the records of the 20% window: its
  // error is sqrt(0.2/0.5) = 0.63 of the other's, to within the ~10% scatter of each.
  const double narrow = points[8].steady.stress_ratio.error;
  const double wide = points[9].steady.stress_ratio.error;
  EXPECT_NEAR(wide / narrow, std::sqrt(0.2 / 0.5), 0.15);
}

TEST(RunLengthStudy, SkipsPrefixesTooShortForAWindow) {
  const ConstructedRun run(20, 5);
  const double fractions[] = {0.2};
  // L/16 and L/8 hold 1 and 2 records, L/4 holds 5: three prefixes are left.
  EXPECT_EQ(run_length_study(run.series, 4, fractions).size(), 3u);
  EXPECT_TRUE(run_length_study(ConstructedRun(3, 5).series, 4, fractions).empty());
}

}  // namespace
}  // namespace orowan::bench
