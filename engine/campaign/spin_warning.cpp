#include "engine/campaign/spin_warning.hpp"

#include <fmt/format.h>

#include <vector>

#include "support/wrapped_text.hpp"
#include "engine/campaign/spin_stability.hpp"

namespace orowan::engine {

std::string spin_warning_block(const Campaign& campaign) {
  const std::vector<SpinUnstableGroup> groups = spin_unstable_groups(campaign);
  if (groups.empty()) return {};
  std::size_t runs = 0;
  for (const SpinUnstableGroup& group : groups) runs += group.shear_runs;
  // The header follows the log prefix: short enough for both on one line.
  std::string block = fmt::format("{} frictional shear runs with time_step > dt_spin:", runs);
  for (const SpinUnstableGroup& group : groups) {
    block += fmt::format("\n  - alpha {} e {}: {} runs, dt_spin {:.3g} s < time_step {:.3g} s",
                         group.alpha, group.restitution, group.shear_runs, group.bound,
                         campaign.time_step.max);
  }
  const std::string explanation =
      "At such a step the tangential damping rings the spins of stick contacts: the Coulomb "
      "cap keeps the runs from blowing up, so they complete, but their contacts slide where "
      "they should stick, biasing mu_b (kernel/stability.hpp, bench/accuracy.md).";
  for (const std::string& line : support::wrapped_lines(explanation, spin_warning_width, "  "))
    block += "\n" + line;
  // The fix on a line of its own, so that the YAML is never broken across lines.
  return block + "\n  A stable step for each run: `time_step: {max: ..., policy: stable}`";
}

}  // namespace orowan::engine
