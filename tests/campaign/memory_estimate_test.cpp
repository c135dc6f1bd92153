// The memory estimate of a campaign's ranks: the pair count it assumes against the kernel's
// own neighbour list, and the terms that friction and recording add. (Against a measured
// resident size: tests/cli/plan_memory_test.sh.)

#include "engine/campaign/memory_estimate.hpp"

#include <gtest/gtest.h>

#include "engine/campaign/cost_model.hpp"
#include "engine/store/recorded_series.hpp"
#include "kernel/simulation.hpp"

namespace orowan::engine {
namespace {

PlannedRun run_of(RunKind kind, int cells_x, int rows, double friction) {
  PlannedRun run;
  run.kind = kind;
  run.scene.shape = {cells_x, rows, 0.05};
  run.shear = {.shear_rate = 1.0, .friction = friction};
  run.steps = 20000;
  run.record_interval = 200;
  return run;
}

double term(const MemoryEstimate& estimate, const std::string& name) {
  for (const MemoryTerm& entry : estimate.terms)
    if (entry.name == name) return entry.bytes;
  return 0.0;
}

// Shells of the triangular lattice at b, sqrt(3) b, 2 b (b = (1 - alpha) d), 6 neighbours each.
TEST(MemoryEstimate, PairsPerParticleCountTheLatticeShellsInsideTheCutoff) {
  EXPECT_DOUBLE_EQ(listed_pairs_per_particle(0.05, 0.5), 3.0);  // 1.645 d > 1.5 d
  EXPECT_DOUBLE_EQ(listed_pairs_per_particle(0.2, 0.5), 6.0);   // 1.386 d < 1.5 d
  EXPECT_DOUBLE_EQ(listed_pairs_per_particle(0.3, 0.5), 9.0);   // 2 b = 1.4 d
}

TEST(MemoryEstimate, PairsPerParticleMatchTheKernelsList) {
  const PlannedRun run = run_of(RunKind::relaxation, 100, 40, 0.0);
  kernel::Simulation simulation(run.scene);
  simulation.start_relaxation();
  const double particles = static_cast<double>(particle_count(run.scene.shape, run.scene.material));
  const double measured = static_cast<double>(simulation.neighbor_list().size()) / particles;
  // The list leaves out wall-wall pairs, so it holds a little less than 3 per particle.
  EXPECT_NEAR(measured, listed_pairs_per_particle(0.05, run.scene.skin_fraction), 0.3);
}

TEST(MemoryEstimate, FrictionAddsTheHistoryAndASecondList) {
  const MemoryEstimate frictionless = worker_memory(run_of(RunKind::shear, 100, 40, 0.0), 1);
  const MemoryEstimate frictional = worker_memory(run_of(RunKind::shear, 100, 40, 0.1), 1);
  EXPECT_EQ(term(frictionless, "tangential history"), 0.0);
  EXPECT_GT(term(frictional, "tangential history"), 0.0);
  EXPECT_DOUBLE_EQ(term(frictional, "neighbour lists"),
                   2.0 * term(frictionless, "neighbour lists"));
  EXPECT_GT(frictional.total_bytes(), frictionless.total_bytes());
}

TEST(MemoryEstimate, OnlyShearRunsHoldASeriesAndTheLargestRunIsFound) {
  EXPECT_EQ(term(worker_memory(run_of(RunKind::relaxation, 100, 40, 0.0), 1), "recorded series"),
            0.0);
  // 100 records of every observable, 1.5 x for the vector's growth.
  EXPECT_DOUBLE_EQ(term(worker_memory(run_of(RunKind::shear, 100, 40, 0.0), 1), "recorded series"),
                   1.5 * 100 * observable_count * 8.0);
  RunPlan plan;
  plan.runs = {run_of(RunKind::relaxation, 400, 40, 0.0), run_of(RunKind::shear, 400, 40, 0.1),
               run_of(RunKind::shear, 100, 40, 0.1)};
  plan.relaxation_count = 1;
  EXPECT_EQ(most_demanding_run(plan), 1u);
  EXPECT_GT(master_memory(plan).total_bytes(), process_bytes);
  // One process serially: the process and the plan once, the master's own terms added.
  const double worker = worker_memory(plan.runs[1], plan.runs.size()).total_bytes();
  const double master = master_memory(plan).total_bytes();
  const double plan_bytes = master - process_bytes - 3 * 300.0 - 4e6;
  EXPECT_NEAR(serial_memory(plan).total_bytes(), worker + master - process_bytes - plan_bytes, 1.0);
}

}  // namespace
}  // namespace orowan::engine
