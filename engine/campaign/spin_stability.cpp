#include "engine/campaign/spin_stability.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "kernel/stability.hpp"

namespace orowan::engine {

std::vector<SpinUnstableGroup> spin_unstable_groups(const Campaign& campaign) {
  const Grid& grid = campaign.grid;
  const auto frictional = static_cast<std::size_t>(std::count_if(
      grid.friction.begin(), grid.friction.end(), [](double mu) { return mu > 0.0; }));
  std::vector<SpinUnstableGroup> groups;
  if (frictional == 0) return groups;
  const std::size_t runs_per_group = frictional * grid.sizes.size() * grid.shear_rate.size();
  for (const double alpha : grid.alpha) {
    for (const double restitution : grid.restitution) {
      const double bound = kernel::max_stable_spin_time_step(campaign.material, alpha, restitution);
      if (campaign.time_step > bound) groups.push_back({alpha, restitution, bound, runs_per_group});
    }
  }
  return groups;
}

std::string describe_spin_instability(const Campaign& campaign) {
  const std::vector<SpinUnstableGroup> groups = spin_unstable_groups(campaign);
  if (groups.empty()) return {};
  std::size_t runs = 0;
  std::string where;
  for (const SpinUnstableGroup& group : groups) {
    runs += group.shear_runs;
    where += fmt::format("{}alpha {} e {} (dt_spin {:.3g} s)", where.empty() ? "" : ", ",
                         group.alpha, group.restitution, group.bound);
  }
  return fmt::format(
      "{} frictional shear runs have time_step {:.3g} s above the spin stability bound of their "
      "stick contacts (kernel/stability.hpp): {}; they run (the Coulomb cap keeps them from "
      "blowing up) but their contacts slide where they should stick, biasing mu_b "
      "(bench/accuracy.md)",
      runs, campaign.time_step, where);
}

}  // namespace orowan::engine
