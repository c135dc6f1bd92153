#pragma once
// Per-particle states of many runs: /results/relaxed/<field> [relaxations, max particles] and
// /results/final/<field> [shear runs, max particles] (dimension scales `run`, `particle`); a row
// holds the run's particle_count entries, the rest stays NaN (contacts: -1). A worker writes the
// row of the run it holds.

#include <array>
#include <cstddef>
#include <string>

#include "engine/store/particle_state.hpp"
#include "hdf5/dataset.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {

class StateTable {
 public:
  static StateTable create(const hdf5::Object& file, const std::string& group, std::size_t rows,
                           std::size_t max_particles);
  static StateTable open(const hdf5::Object& file, const std::string& group);
  // The values of the scales `run` (run rows from `first_run_row`) and `particle`; one rank
  // writes them once, after create.
  static void write_scales(const hdf5::Object& file, const std::string& group,
                           std::size_t first_run_row);

  std::size_t particle_capacity() const;
  void write(std::size_t row, const ParticleState& state) const;
  ParticleState read(std::size_t row, std::size_t particles) const;

 private:
  std::array<hdf5::Dataset, store_layout::particle_fields.size()> fields_;
  hdf5::Dataset contacts_;
};

}  // namespace orowan::engine
