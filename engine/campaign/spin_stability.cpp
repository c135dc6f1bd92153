#include "engine/campaign/spin_stability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

#include "engine/campaign/run_plan.hpp"
#include "kernel/stability.hpp"

namespace orowan::engine {

std::vector<SpinUnstableGroup> spin_unstable_groups(const Campaign& campaign) {
  std::vector<SpinUnstableGroup> groups;
  for (const PlannedRun& run : plan_runs(campaign).runs) {
    if (run.kind != RunKind::shear || run.shear.friction <= 0.0) continue;
    const double alpha = run.scene.shape.alpha, restitution = run.scene.restitution;
    const double bound = kernel::max_stable_spin_time_step(campaign.material, alpha, restitution);
    if (run.scene.time_step <= bound) continue;
    const auto group = std::find_if(groups.begin(), groups.end(), [&](const SpinUnstableGroup& g) {
      return g.alpha == alpha && g.restitution == restitution;
    });
    if (group != groups.end()) {
      ++group->shear_runs;
    } else {
      groups.push_back({alpha, restitution, bound, 1});
    }
  }
  std::sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) {
    return std::tie(a.alpha, a.restitution) < std::tie(b.alpha, b.restitution);
  });
  return groups;
}

}  // namespace orowan::engine
