#include "app/store_runs.hpp"

#include "hdf5/dataset.hpp"
#include "hdf5/object.hpp"
#include "store/store_layout.hpp"

namespace orowan::app {

bool StoreRuns::ended(std::size_t row) const {
  return records[row].status == engine::RunStatus::done ||
         records[row].status == engine::RunStatus::failed;
}

double StoreRuns::planned_particle_steps(std::size_t row) const {
  return static_cast<double>(particles[row]) * static_cast<double>(steps[row]);
}

double StoreRuns::remaining_particle_steps(std::size_t row) const {
  if (ended(row)) return 0.0;
  return static_cast<double>(particles[row]) *
         static_cast<double>(steps[row] - records[row].steps_done);
}

StoreRuns read_store_runs(const engine::Store& store) {
  const hdf5::File& file = store.file();
  const auto column = [](const char* name) { return std::string(store_layout::runs) + "/" + name; };
  StoreRuns runs;
  runs.ids = store.runs().ids();
  runs.records = store.runs().records();
  runs.provenance = store.runs().provenance();
  runs.kind = hdf5::read_vector<std::int8_t>(file, column("kind"));
  runs.cells_x = hdf5::read_vector<std::int64_t>(file, column("N_x"));
  runs.rows = hdf5::read_vector<std::int64_t>(file, column("N_y"));
  runs.particles = hdf5::read_vector<std::int64_t>(file, column("particle_count"));
  runs.steps = hdf5::read_vector<std::int64_t>(file, column("steps"));
  runs.alpha = hdf5::read_vector<double>(file, column("alpha"));
  runs.restitution = hdf5::read_vector<double>(file, column("restitution"));
  runs.shear_rate = hdf5::read_vector<double>(file, column("shear_rate"));
  runs.friction = hdf5::read_vector<double>(file, column("friction"));
  runs.estimated_core_seconds = hdf5::read_vector<double>(
      file, std::string(store_layout::provenance_runs) + "/estimated_core_seconds");
  runs.adaptive = hdf5::has_attribute(hdf5::Group::open(file, store_layout::campaign),
                                      store_layout::campaign_attribute::target_relative_error);
  return runs;
}

}  // namespace orowan::app
