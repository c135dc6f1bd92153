#pragma once
// The runs of a campaign: the full product of its grid, with the relaxations they share.
//
// One relaxation per (size, alpha, e) serves every shear run that starts from it (mu_p and the
// shear rate do not enter the relaxation). Run identity is a stable hash of the parameters
// and the protocol, so it does not depend on the order of the grid lists in the file.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/campaign/campaign.hpp"
#include "kernel/scene.hpp"

namespace orowan::engine {

enum class RunKind : std::int8_t { relaxation = 0, shear = 1 };

struct PlannedRun {
  RunKind kind = RunKind::shear;
  std::string id;               // 16 hex digits, stable hash of parameters + protocol
  kernel::Scene scene;          // material, shape, e, dt
  kernel::ShearSettings shear;  // shear runs only
  long steps = 0;               // relaxation_steps or shear_steps
  long record_interval = 0;     // also for relaxations: the kernel's blow-up detector checks
                                // at recording steps (relaxation records are not stored)
  long checkpoint_interval = 0;
  // Shear runs only: the rule that may end them before `steps` (absent: fixed length).
  std::optional<AdaptiveStop> adaptive_stop;
  // Shear runs only: steps between two snapshots, in this run's steps (0: none).
  long snapshot_interval = 0;
  std::size_t relaxation_index = 0;  // shear runs: index (in the plan) of their relaxation
  double estimated_cost = 0.0;       // cost model: expected core-seconds
};

struct RunPlan {
  std::vector<PlannedRun> runs;  // relaxations first (indices 0..relaxation_count-1), then shear
  std::size_t relaxation_count = 0;
  std::size_t shear_count() const { return runs.size() - relaxation_count; }
};

RunPlan plan_runs(const Campaign& campaign);

}  // namespace orowan::engine
