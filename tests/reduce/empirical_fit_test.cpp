// The empirical fit of mu_b (reduce/empirical_fit.hpp) and the plateau fit
// (reduce/plateau_fit.hpp) recover the parameters of synthetic data generated from their own
// formula with noise, within the errors they report.

#include "reduce/empirical_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "engine/campaign/dislocation_speeds.hpp"
#include "kernel/bicrystal.hpp"
#include "kernel/tsuji_damping.hpp"
#include "reduce/plateau_fit.hpp"

namespace orowan::reduce {
namespace {

// The study's grid: sizes, alphas, the rates whose v_d/v_s stays in the
// single-dislocation range (< 0.6), mu_p and e, with v_d/v_s from the engine's formulas.
std::vector<FrictionSample> study_grid() {
  const kernel::Material material;
  std::vector<FrictionSample> grid;
  for (const auto& [cells_x, rows] : {std::pair{100, 40}, {200, 40}, {400, 40}, {100, 80}})
    for (const double alpha : {0.03, 0.05, 0.07, 0.09})
      for (const double rate : {0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0})
        for (const double friction : {0.0, 1e-3, 1e-2, 0.1, 0.3})
          for (const double restitution : {0.2, 0.4, 0.6, 0.8}) {
            const auto geometry = kernel::bicrystal_geometry({cells_x, rows, alpha}, material);
            const double ratio =
                engine::dislocation_speed(geometry, rate) / engine::sound_speed(material, alpha);
            if (ratio > 0.6) continue;
            grid.push_back({0.0, friction, kernel::tsuji_kappa(restitution), alpha, ratio});
          }
  return grid;
}

EmpiricalModel study_model() {
  EmpiricalModel model;
  model.parameters = EmpiricalModel::study;
  return model;
}

// mu_b = model * exp(noise), noise ~ N(0, 0.05^2): the fit on log mu_b is then the maximum
// likelihood fit. Reference: the generating parameters (the study's). Tolerance: each fitted
// parameter within 4 of its reported errors (a 4-sigma bound for 4 parameters fails by chance
// with probability ~2.5e-4), and the residual within 10% of the noise.
TEST(EmpiricalFit, RecoversTheGeneratingParametersWithinTheirErrors) {
  const EmpiricalModel truth = study_model();
  std::vector<FrictionSample> samples = study_grid();
  ASSERT_GT(samples.size(), 500u);
  std::mt19937_64 random(42);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (FrictionSample& sample : samples) sample.mu_b = truth.mu_b(sample) * std::exp(noise(random));
  const EmpiricalFit fit = fit_empirical(samples);
  ASSERT_TRUE(fit.converged) << fit.status;
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_TRUE(fit.determined[k]);
    EXPECT_GT(fit.errors[k], 0.0);
    EXPECT_NEAR(fit.model.parameters[k], truth.parameters[k], 4.0 * fit.errors[k])
        << EmpiricalModel::names[k];
  }
  EXPECT_NEAR(fit.residual_standard_deviation, 0.05, 0.005);
}

// The reported errors are the real scatter of the estimates: over 100 noise realisations the
// standard deviation of each fitted parameter equals the mean reported error to 20% (the
// uncertainty of a standard deviation from 100 samples is 7%), and the mean estimate is
// unbiased to 3 standard errors of the ensemble mean. Noise 0.1 in log mu_b.
TEST(EmpiricalFit, ReportedErrorsMatchTheScatterOfTheEstimates) {
  const EmpiricalModel truth = study_model();
  const std::vector<FrictionSample> grid = study_grid();
  std::mt19937_64 random(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  const int ensemble = 100;
  std::array<double, 4> sum{}, sum_squares{}, sum_errors{};
  for (int e = 0; e < ensemble; ++e) {
    std::vector<FrictionSample> samples = grid;
    for (FrictionSample& sample : samples)
      sample.mu_b = truth.mu_b(sample) * std::exp(noise(random));
    const EmpiricalFit fit = fit_empirical(samples);
    ASSERT_TRUE(fit.converged) << fit.status;
    for (std::size_t k = 0; k < 4; ++k) {
      sum[k] += fit.model.parameters[k];
      sum_squares[k] += fit.model.parameters[k] * fit.model.parameters[k];
      sum_errors[k] += fit.errors[k];
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    const double mean = sum[k] / ensemble;
    const double scatter = std::sqrt(sum_squares[k] / ensemble - mean * mean);
    const double reported = sum_errors[k] / ensemble;
    EXPECT_NEAR(scatter / reported, 1.0, 0.2) << EmpiricalModel::names[k];
    EXPECT_NEAR(mean, truth.parameters[k], 3.0 * scatter / std::sqrt(ensemble))
        << EmpiricalModel::names[k];
  }
}

// With mu_p = 0 on every run the friction term has no data: it is reported not determined and
// the other three are still fitted (exactly, without noise).
TEST(EmpiricalFit, TermWithoutDataIsNotDetermined) {
  const EmpiricalModel truth = study_model();
  std::vector<FrictionSample> samples;
  for (FrictionSample sample : study_grid()) {
    if (sample.friction != 0.0) continue;
    sample.mu_b = truth.mu_b(sample);
    samples.push_back(sample);
  }
  const EmpiricalFit fit = fit_empirical(samples);
  ASSERT_TRUE(fit.converged) << fit.status;
  EXPECT_FALSE(fit.determined[1]);
  EXPECT_TRUE(std::isnan(fit.errors[1]));
  EXPECT_EQ(fit.model.parameters[1], 0.0);
  for (const std::size_t k : {0u, 2u, 3u})
    EXPECT_NEAR(fit.model.parameters[k], truth.parameters[k], 1e-6 * std::abs(truth.parameters[k]));
  EXPECT_LT(fit.log_residual_rms, 1e-8);
}

TEST(EmpiricalFit, RejectsNonPositiveFriction) {
  std::vector<FrictionSample> samples = study_grid();
  for (FrictionSample& sample : samples) sample.mu_b = 0.01;
  samples[3].mu_b = -1e-4;
  EXPECT_THROW(fit_empirical(samples), std::invalid_argument);
}

ReducedRun plateau_run(double rate, double friction, double mu_b, double error, bool single) {
  ReducedRun run;
  run.cells_x = 400;
  run.rows = 40;
  run.restitution = 0.4;
  run.shear_rate = rate;
  run.friction = friction;
  run.mu_b.mean = mu_b;
  run.mu_b.error = error;
  run.mu_b.reliable = true;
  run.single_dislocation = single;
  // As fit_reduced_runs marks it: a valid run, in the regime when it has one dislocation.
  run.numerically_valid = run.fit_candidate = true;
  run.in_regime = single;
  return run;
}

// Plateau: runs at the lowest rate generated from mu_0 + c mu_p with Gaussian noise of known
// sd 2e-5 (weights 1/sd^2), the study's (400,40) values as truth. Reference: the generating
// parameters; tolerance 4 reported errors. Faster runs and a run outside the single-dislocation
// regime (deliberately far off the line) must be left out, or the fit would miss by far more.
TEST(PlateauFit, RecoversInterceptAndSlopeFromTheLowestRateSingleDislocationRuns) {
  const double mu_0 = study_plateau_mu_0, slope = study_plateau_slope, sd = 2e-5;
  std::mt19937_64 random(9);
  std::normal_distribution<double> noise(0.0, sd);
  std::vector<ReducedRun> runs;
  for (int repeat = 0; repeat < 4; ++repeat)
    for (const double friction : {0.0, 1e-4, 1e-3, 1e-2, 0.03})
      runs.push_back(
          plateau_run(0.003, friction, mu_0 + slope * friction + noise(random), sd, true));
  runs.push_back(plateau_run(0.003, 0.0, 0.5, sd, false));  // broken crystal: excluded
  runs.push_back(plateau_run(0.3, 0.0, 0.2, sd, true));     // faster: excluded
  const PlateauFit fit = fit_plateau(runs, {});
  ASSERT_TRUE(fit.determined) << fit.reason;
  EXPECT_EQ(fit.run_count, 20u);
  EXPECT_DOUBLE_EQ(fit.shear_rate, 0.003);
  EXPECT_TRUE(fit.weighted);
  EXPECT_NEAR(fit.mu_0, mu_0, 4.0 * fit.mu_0_error);
  EXPECT_NEAR(fit.slope, slope, 4.0 * fit.slope_error);
  EXPECT_LT(fit.mu_0_error, 2e-5);  // 20 points of sd 2e-5: the intercept is well determined
  EXPECT_EQ(plateau_subset(runs, {}).size(), 20u);
}

TEST(PlateauFit, SaysWhyWhenThereIsOnlyOneFriction) {
  std::vector<ReducedRun> runs;
  for (int i = 0; i < 5; ++i) runs.push_back(plateau_run(0.01, 0.0, 1e-3, 1e-5, true));
  const PlateauFit fit = fit_plateau(runs, {});
  EXPECT_FALSE(fit.determined);
  EXPECT_NE(fit.reason.find("distinct mu_p"), std::string::npos);
}

}  // namespace
}  // namespace orowan::reduce
