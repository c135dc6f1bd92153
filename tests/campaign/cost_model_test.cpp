// The cost model, the schedule estimate and the cluster job shape.

#include "engine/campaign/cost_model.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "campaign_text.hpp"
#include "engine/campaign/job_shape.hpp"
#include "engine/campaign/schedule_estimate.hpp"

namespace orowan::engine {
namespace {

using testing::join;
using testing::parse;
using testing::valid_lines;

PlannedRun shear_run(int cells_x, int rows, long steps, double friction) {
  PlannedRun run;
  run.kind = RunKind::shear;
  run.scene.shape = {cells_x, rows, 0.05};
  run.shear = {.shear_rate = 1.0, .friction = friction};
  run.steps = steps;
  return run;
}

// kernel/bicrystal.hpp: N = N_x N_y + N_y / 2 mobile, N_x bottom wall, N_x + 1 top wall.
TEST(CostModel, ParticleCountIsMobilePlusBothWalls) {
  const kernel::Material material;
  EXPECT_EQ(particle_count({100, 40, 0.05}, material), 100u * 40u + 20u + 100u + 101u);
  EXPECT_EQ(particle_count({400, 40, 0.03}, material), 16821u);
}

TEST(CostModel, MonotoneInParticlesAndSteps) {
  for (const double friction : {0.0, 0.1}) {
    const double base = estimated_core_seconds(shear_run(100, 40, 100000, friction));
    EXPECT_GT(estimated_core_seconds(shear_run(200, 40, 100000, friction)), base);
    EXPECT_GT(estimated_core_seconds(shear_run(100, 80, 100000, friction)), base);
    EXPECT_GT(estimated_core_seconds(shear_run(100, 40, 100001, friction)), base);
    // Linear: particle-steps / speed.
    EXPECT_DOUBLE_EQ(estimated_core_seconds(shear_run(100, 40, 200000, friction)), 2.0 * base);
  }
}

TEST(CostModel, FrictionTakesTheFrictionalSpeed) {
  const KernelSpeed speed{.frictionless = 4.0e7, .frictional = 1.0e7};
  const PlannedRun frictionless = shear_run(100, 40, 1000, 0.0);
  const PlannedRun frictional = shear_run(100, 40, 1000, 1e-4);
  EXPECT_FALSE(is_frictional(frictionless));
  EXPECT_TRUE(is_frictional(frictional));
  EXPECT_DOUBLE_EQ(estimated_core_seconds(frictionless, speed), 4221.0 * 1000.0 / 4.0e7);
  EXPECT_DOUBLE_EQ(estimated_core_seconds(frictional, speed), 4221.0 * 1000.0 / 1.0e7);
  PlannedRun relaxation = frictional;
  relaxation.kind = RunKind::relaxation;  // relaxations run at mu_p = 0
  EXPECT_FALSE(is_frictional(relaxation));
  // The calibrated kernel is slower with friction (tangential history, torques, spins).
  for (const kernel::KernelPath path : {kernel::KernelPath::baseline, kernel::KernelPath::avx512})
    EXPECT_LT(calibrated_kernel_speed(path).frictional, calibrated_kernel_speed(path).frictionless);
}

// The estimates use the speed of the kernel path that runs: the AVX-512 path's on a process
// that runs it, which is faster than the baseline's with friction (as fast without).
TEST(CostModel, EstimatesUseTheActivePathsSpeed) {
  using kernel::KernelPath;
  EXPECT_GE(calibrated_kernel_speed(KernelPath::avx512).frictionless,
            calibrated_kernel_speed(KernelPath::baseline).frictionless);
  EXPECT_GT(calibrated_kernel_speed(KernelPath::avx512).frictional,
            calibrated_kernel_speed(KernelPath::baseline).frictional);
  const KernelSpeed active = calibrated_kernel_speed(kernel::active_kernel_path());
  const PlannedRun run = shear_run(100, 40, 1000, 0.1);
  EXPECT_DOUBLE_EQ(estimated_core_seconds(run), 4221.0 * 1000.0 / active.frictional);
}

TEST(CostModel, PlanCarriesTheEstimates) {
  const RunPlan plan = plan_runs(parse(join(valid_lines())));
  for (const PlannedRun& run : plan.runs) {
    EXPECT_GT(run.estimated_cost, 0.0);
    EXPECT_DOUBLE_EQ(run.estimated_cost, estimated_core_seconds(run));
  }
}

double total_cost(const RunPlan& plan) {
  return std::accumulate(
      plan.runs.begin(), plan.runs.end(), 0.0,
      [](double sum, const PlannedRun& run) { return sum + run.estimated_cost; });
}

// List scheduling never idles a worker while a run may start, so (Graham 1969, with
// precedence) total / W <= makespan <= total / W + (1 - 1/W) critical path, and the makespan
// is at least the longest chain; one worker takes exactly the total.
TEST(ScheduleEstimate, WithinTheListSchedulingBounds) {
  const RunPlan plan = plan_runs(parse(join(valid_lines())));
  const double total = total_cost(plan);
  const ScheduleEstimate serial = estimate_schedule(plan, 1);
  EXPECT_NEAR(serial.makespan, total, 1e-9 * total);
  EXPECT_NEAR(serial.efficiency(), 1.0, 1e-9);
  for (const int workers : {2, 3, 5, 8, 64}) {
    const ScheduleEstimate estimate = estimate_schedule(plan, workers);
    EXPECT_NEAR(estimate.busy_core_seconds, total, 1e-9 * total);
    EXPECT_GE(estimate.makespan * (1 + 1e-12), total / workers) << workers;
    EXPECT_GE(estimate.makespan * (1 + 1e-12), estimate.critical_path) << workers;
    EXPECT_LE(estimate.makespan,
              (total / workers + (1.0 - 1.0 / workers) * estimate.critical_path) * (1 + 1e-12))
        << workers;
  }
  // More workers than runs: the longest chain alone.
  EXPECT_NEAR(estimate_schedule(plan, 1000).makespan, estimate_schedule(plan, 1000).critical_path,
              1e-9 * total);
}

TEST(ScheduleEstimate, CriticalPathIsTheLongestRelaxationAndShearChain) {
  const RunPlan plan = plan_runs(parse(join(valid_lines())));
  double longest_chain = 0.0;
  for (std::size_t i = plan.relaxation_count; i < plan.runs.size(); ++i) {
    longest_chain =
        std::max(longest_chain, plan.runs[i].estimated_cost +
                                    plan.runs[plan.runs[i].relaxation_index].estimated_cost);
  }
  EXPECT_DOUBLE_EQ(estimate_schedule(plan, 4).critical_path, longest_chain);
}

TEST(JobShape, JobsCoverTheMakespan) {
  const RunPlan plan = plan_runs(parse(join(valid_lines())));
  const double makespan = estimate_schedule(plan, 2).makespan;
  for (const double fraction : {0.05, 0.3, 0.99, 2.0}) {
    const double walltime = 10.0 + fraction * makespan;
    const JobShape shape = suggest_job_shape(plan, 2, walltime, 10.0);
    EXPECT_EQ(shape.ranks, 3);
    EXPECT_EQ(shape.requeues, shape.jobs - 1);
    const double computing = walltime - 10.0;
    EXPECT_GE(shape.jobs * computing, makespan) << fraction;
    EXPECT_LT((shape.jobs - 1) * computing, makespan) << fraction;
    EXPECT_GE(shape.allocated_core_hours, shape.compute_core_hours);
  }
  EXPECT_THROW(suggest_job_shape(plan, 2, 10.0, 10.0), std::invalid_argument);
}

}  // namespace
}  // namespace orowan::engine
