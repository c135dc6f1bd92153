// The expected cost of adaptive campaigns (engine/campaign/expected_cost.hpp): never above the
// full-length upper bound, full length where no stop is possible, and within its stated error
// of the measured stop steps of campaigns/adaptive.yaml.

#include "engine/campaign/expected_cost.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/campaign/campaign.hpp"
#include "engine/campaign/cost_model.hpp"
#include "engine/campaign/run_plan.hpp"

namespace orowan::engine {
namespace {

Campaign shipped(const char* name) {
  return load_campaign(std::string(OROWAN_CAMPAIGNS_DIR) + "/" + name);
}

// Relative slack for ratios that the model hits exactly (e.g. 630000 / 450000 = 1.40).
constexpr double rounding = 1e-9;

TEST(ExpectedCost, NeverAboveTheUpperBound) {
  for (const char* name : {"adaptive.yaml", "paper-slice.yaml"}) {
    const RunPlan plan = plan_runs(shipped(name));
    for (const PlannedRun& run : plan.runs) {
      EXPECT_LE(expected_steps(run), run.steps) << name << " " << run.id;
      EXPECT_LE(expected_core_seconds(run), run.estimated_cost) << name << " " << run.id;
      EXPECT_GT(expected_core_seconds(run), 0.0) << name << " " << run.id;
      if (run.kind == RunKind::shear) {
        EXPECT_LE(earliest_stop_step(run), expected_steps(run)) << name << " " << run.id;
      } else {
        EXPECT_EQ(expected_steps(run), run.steps) << name << " " << run.id;  // never stop early
      }
    }
  }
}

// At 0.003 /s the 100 s of shear reach a strain of 0.3, below min_strain 1: no check may stop
// the run, so it takes its full length.
TEST(ExpectedCost, SlowestPaperSliceRunTakesItsFullLength) {
  const RunPlan plan = plan_runs(shipped("paper-slice.yaml"));
  int slowest_runs = 0;
  for (const PlannedRun& run : plan.runs) {
    if (run.kind != RunKind::shear || run.shear.shear_rate != 0.003) continue;
    ++slowest_runs;
    EXPECT_EQ(expected_steps(run), run.steps) << run.id;
    EXPECT_DOUBLE_EQ(expected_core_seconds(run), run.estimated_cost) << run.id;
  }
  EXPECT_EQ(slowest_runs, 1);
}

TEST(ExpectedCost, FixedLengthRunsTakeTheirFullLength) {
  const RunPlan plan = plan_runs(shipped("paper.yaml"));  // no adaptive_stop
  for (std::size_t i = 0; i < plan.runs.size(); i += 97) {
    EXPECT_EQ(expected_steps(plan.runs[i]), plan.runs[i].steps);
  }
  EXPECT_THROW(earliest_stop_step(plan.runs.back()), std::invalid_argument);
}

struct MeasuredStop {
  double shear_rate, friction;
  long steps;
};

// Measured stop steps of the 10 shear runs of campaigns/adaptive.yaml as shipped (target 2%),
// from bench/adaptive_stopping.md (section "Target 2%", column "steps"): the measurement the
// model's P and its stated error were calibrated on.
constexpr std::array<MeasuredStop, 10> adaptive_yaml_stops{{
    {0.5, 0.0, 450000},
    {0.5, 0.1, 450000},
    {1.0, 0.0, 225000},
    {1.0, 0.1, 225000},
    {2.0, 0.0, 120000},
    {2.0, 0.1, 780000},
    {5.0, 0.0, 195000},
    {5.0, 0.1, 105000},
    {10.0, 0.0, 105000},
    {10.0, 0.1, 105000},
}};

TEST(ExpectedCost, WithinItsStatedErrorOfTheMeasuredStops) {
  const RunPlan plan = plan_runs(shipped("adaptive.yaml"));
  ASSERT_EQ(plan.shear_count(), adaptive_yaml_stops.size());
  double min_ratio = 1e300, max_ratio = 0.0, sum_log_squared = 0.0;
  for (const MeasuredStop& measured : adaptive_yaml_stops) {
    const PlannedRun* run = nullptr;
    for (const PlannedRun& candidate : plan.runs) {
      if (candidate.kind == RunKind::shear && candidate.shear.shear_rate == measured.shear_rate &&
          candidate.shear.friction == measured.friction)
        run = &candidate;
    }
    ASSERT_NE(run, nullptr) << measured.shear_rate << " " << measured.friction;
    // The measured stop obeys the hard bounds (a)-(c): the model's floor is exact.
    EXPECT_LE(earliest_stop_step(*run), measured.steps) << measured.shear_rate;
    const double ratio =
        static_cast<double>(expected_steps(*run)) / static_cast<double>(measured.steps);
    EXPECT_GE(ratio, stop_model_error.min_ratio * (1.0 - rounding))
        << measured.shear_rate << " " << measured.friction;
    EXPECT_LE(ratio, stop_model_error.max_ratio * (1.0 + rounding))
        << measured.shear_rate << " " << measured.friction;
    min_ratio = std::min(min_ratio, ratio);
    max_ratio = std::max(max_ratio, ratio);
    sum_log_squared += std::log(ratio) * std::log(ratio);
  }
  const double rms_log_ratio =
      std::sqrt(sum_log_squared / static_cast<double>(adaptive_yaml_stops.size()));
  EXPECT_LE(rms_log_ratio, stop_model_error.rms_log_ratio + 0.005);
  // The stated error is the model's own, not a loose bound: it is updated with P.
  EXPECT_NEAR(min_ratio, stop_model_error.min_ratio, 0.005);
  EXPECT_NEAR(max_ratio, stop_model_error.max_ratio, 0.005);
  EXPECT_NEAR(rms_log_ratio, stop_model_error.rms_log_ratio, 0.005);
}

}  // namespace
}  // namespace orowan::engine
