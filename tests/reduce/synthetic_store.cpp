#include "tests/reduce/synthetic_store.hpp"

#include <mpi.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "engine/campaign/campaign.hpp"
#include "engine/store/particle_state.hpp"
#include "engine/store/store.hpp"
#include "store/store_layout.hpp"
#include "kernel/simulation.hpp"

namespace orowan::reduce::testing {

std::size_t observable_index(std::string_view name) {
  const auto& names = store_layout::observables;
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end())
    throw std::invalid_argument("no observable '" + std::string(name) + "' in the store layout");
  return static_cast<std::size_t>(found - names.begin());
}

engine::RecordedSeries zero_series(const engine::PlannedRun& run, std::size_t records) {
  engine::RecordedSeries series;
  for (auto& column : series.columns) column.assign(records, 0.0);
  for (std::size_t t = 0; t < records; ++t) {
    const double step =
        static_cast<double>((t + 1) * static_cast<std::size_t>(run.record_interval));
    series.columns[observable_index("step")][t] = step;
    series.columns[observable_index("strain")][t] =
        run.shear.shear_rate * run.scene.time_step * step;
  }
  return series;
}

engine::RunPlan write_synthetic_store(const std::string& path, const SyntheticStore& spec) {
  const engine::Campaign campaign = engine::parse_campaign(spec.yaml, path + " (synthetic)");
  const engine::RunPlan plan = engine::plan_runs(campaign);
  engine::Store store = engine::Store::create(MPI_COMM_WORLD, path, campaign, plan);
  for (std::size_t row = 0; row < plan.runs.size(); ++row) {
    const engine::PlannedRun& run = plan.runs[row];
    kernel::Simulation simulation(run.scene);
    simulation.start_frozen();
    engine::RunRecord record;
    record.status = engine::RunStatus::done;
    record.steps_done = run.steps;
    record.stop_reason = "completed";
    if (run.kind == engine::RunKind::relaxation) {
      if (spec.relaxed_states) store.relaxed().write(row, engine::particle_state(simulation));
      store.runs().write_record(row, record);
      continue;
    }
    const std::size_t shear_index = row - plan.relaxation_count;
    if (spec.failed_shear_runs.contains(shear_index)) {
      record.status = engine::RunStatus::failed;
      record.steps_done = record.failure_step = 10;
      record.failure_reason = "synthetic failure";
      record.stop_reason = "";
      store.runs().write_record(row, record);
      continue;
    }
    const engine::RecordedSeries series = spec.series(run, shear_index);
    store.series().write(shear_index, series);
    if (spec.final_states)
      store.final_states().write(shear_index, engine::particle_state(simulation));
    record.series_length = static_cast<std::int64_t>(series.size());
    store.runs().write_record(row, record);
  }
  store.close();
  return plan;
}

}  // namespace orowan::reduce::testing
