#include "engine/store/store_extension.hpp"

#include <map>

#include "engine/campaign/cost_model.hpp"

namespace orowan::engine {

std::size_t copy_runs(const Store& from, const Store& to, const RunPlan& to_plan) {
  std::map<std::string, std::size_t> new_row;
  for (std::size_t row = 0; row < to_plan.runs.size(); ++row) new_row[to_plan.runs[row].id] = row;

  const std::vector<std::string> ids = from.runs().ids();
  const std::vector<RunRecord> records = from.runs().records();
  const std::vector<ProvenanceRecord> provenance = from.runs().provenance();
  const std::size_t old_relaxations = from.shape().relaxations;
  std::size_t copied = 0;
  for (std::size_t old_row = 0; old_row < ids.size(); ++old_row) {
    const auto found = new_row.find(ids[old_row]);
    if (found == new_row.end()) continue;
    const std::size_t row = found->second;
    const PlannedRun& run = to_plan.runs[row];
    to.runs().write_record(row, records[old_row]);
    to.runs().write_provenance(row, provenance[old_row]);
    ++copied;
    const RunStatus status = records[old_row].status;
    if (status != RunStatus::done && status != RunStatus::failed) continue;
    const std::size_t particles = particle_count(run.scene.shape, run.scene.material);
    if (run.kind == RunKind::relaxation) {
      to.relaxed().write(row, from.relaxed().read(old_row, particles));
    } else {
      const std::size_t old_shear_row = old_row - old_relaxations;
      const std::size_t shear_row = row - to_plan.relaxation_count;
      const auto length = static_cast<std::size_t>(records[old_row].series_length);
      to.series().write(shear_row, from.series().read(old_shear_row, length));
      to.final_states().write(shear_row, from.final_states().read(old_shear_row, particles));
      if (from.has_snapshots() && to.has_snapshots()) {
        to.snapshots().write(shear_row, from.snapshots().read(old_shear_row, particles));
      }
    }
  }
  return copied;
}

}  // namespace orowan::engine
