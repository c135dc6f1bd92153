// The step budget of the speed-against-error report (bench/accuracy_plan.hpp).
//
// References: the definitions of the plan (every run covers its strain in whole record
// intervals of ~record_strain; the relaxation lasts relaxation_time at dt_0/2), the linear
// stability bound t_c / 2.72 stated in kernel/stability.hpp, and the cost model's
// core-seconds = particles x steps / speed.

#include "bench/accuracy_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orowan::bench {
namespace {

TEST(AccuracyPlan, EveryRunCoversItsStrainInWholeRecordIntervals) {
  const AccuracyPlan plan;
  for (const ShearCase& c : plan.cases) {
    for (const double m : sweep_multipliers(plan)) {
      const double dt = plan.time_step(m);
      const long interval = record_interval(plan, c.shear_rate, dt);
      const long steps = shear_steps(plan, c.shear_rate, dt, plan.sweep_strain);
      const double record_spacing = c.shear_rate * dt * static_cast<double>(interval);
      EXPECT_EQ(steps % interval, 0) << "rate " << c.shear_rate << " m " << m;
      EXPECT_GE(c.shear_rate * dt * static_cast<double>(steps), plan.sweep_strain * (1 - 1e-12));
      EXPECT_LT(c.shear_rate * dt * static_cast<double>(steps), plan.sweep_strain + record_spacing);
      // Rounding to whole steps keeps the spacing within 6% of its target at m <= 12.
      EXPECT_NEAR(record_spacing / plan.record_strain, 1.0, 0.06)
          << "rate " << c.shear_rate << " m " << m;
    }
  }
  // rate 1 /s, dt_0 = 8.9e-6 s: a record every round(1e-3 / 8.9e-6) = 112 steps.
  EXPECT_EQ(record_interval(plan, 1.0, 8.9e-6), 112);
}

TEST(AccuracyPlan, ScalingShortensEverythingButKeepsTheRecordCount) {
  const AccuracyPlan full;
  const AccuracyPlan quick = full.scaled(0.1);
  EXPECT_NEAR(quick.sweep_strain, 0.1 * full.sweep_strain, 1e-15);
  EXPECT_NEAR(quick.run_length_strain, 0.1 * full.run_length_strain, 1e-15);
  EXPECT_NEAR(quick.relaxation_time, 0.1 * full.relaxation_time, 1e-15);
  const double dt = full.time_step(1.0);
  const auto records = [dt](const AccuracyPlan& plan) {
    return shear_steps(plan, 1.0, dt, plan.sweep_strain) / record_interval(plan, 1.0, dt);
  };
  EXPECT_NEAR(static_cast<double>(records(quick)), static_cast<double>(records(full)),
              0.02 * static_cast<double>(records(full)));
  // The relaxation: relaxation_time at dt_0 / 2.
  EXPECT_NEAR(static_cast<double>(relaxation_steps(full)) * full.time_step(0.5),
              full.relaxation_time, full.time_step(0.5));
}

TEST(AccuracyPlan, LinearStabilityBoundIsTheOneOfKernelStability) {
  const AccuracyPlan plan;
  // kernel/stability.hpp: dt_max = t_c / 5 is accepted; Verlet is linearly stable to t_c / 2.72.
  const double contact_time =
      5.0 * kernel::max_stable_time_step(plan.scene.material, plan.scene.shape.alpha);
  EXPECT_NEAR(linear_stability_multiplier(plan) * plan.scene.time_step, contact_time / 2.72,
              1e-3 * contact_time / 2.72);
  EXPECT_GT(linear_stability_multiplier(plan) * plan.scene.time_step,
            kernel::max_stable_time_step(plan.scene.material, plan.scene.shape.alpha));
}

TEST(AccuracyBudget, SumsTheRunsBelowTheStabilityBoundAtTheCalibratedSpeeds) {
  const AccuracyPlan plan;
  const engine::KernelSpeed speed{.frictionless = 4e7, .frictional = 1e7};
  const std::vector<ShearCase> extra = {plan.cases.front()};
  const AccuracyBudget budget = accuracy_budget(plan, extra, speed);
  const double particles =
      static_cast<double>(engine::particle_count(plan.scene.shape, plan.scene.material));
  const double bound = linear_stability_multiplier(plan);
  std::size_t below = 0;
  for (const double m : sweep_multipliers(plan)) below += m <= bound ? 1 : 0;
  ASSERT_EQ(budget.runs.size(), plan.cases.size() * below + extra.size());
  double total = budget.relaxation_core_seconds;
  for (std::size_t i = 0; i < budget.runs.size(); ++i) {
    const PlannedShearRun& run = budget.runs[i];
    const bool is_extra = i + extra.size() >= budget.runs.size();
    EXPECT_EQ(run.extra_path, is_extra);
    EXPECT_LE(run.multiplier, bound);
    EXPECT_EQ(run.strain, run.multiplier == plan.default_multiplier && !is_extra
                              ? plan.run_length_strain
                              : plan.sweep_strain);
    const bool frictional = is_extra || run.shear_case.friction > 0.0;
    EXPECT_NEAR(run.core_seconds,
                particles * static_cast<double>(run.steps) /
                    (frictional ? speed.frictional : speed.frictionless),
                1e-9 * run.core_seconds);
    total += run.core_seconds;
  }
  EXPECT_NEAR(budget.total_core_seconds, total, 1e-9 * total);
  EXPECT_NEAR(budget.relaxation_core_seconds,
              particles * static_cast<double>(relaxation_steps(plan)) / speed.frictionless,
              1e-9 * budget.relaxation_core_seconds);
}

}  // namespace
}  // namespace orowan::bench
