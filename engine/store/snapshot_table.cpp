#include "engine/store/snapshot_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "engine/store/schema_dataset.hpp"

namespace orowan::engine {
namespace {

namespace schema = store_schema;

std::string path_of(std::string_view name) {
  return fmt::format("{}/{}", store_layout::snapshots, name);
}

// One run's block of a per-particle field: every snapshot slot, padded to the store's particle
// capacity with `fill` (a row of the dataset is written whole, in one call).
template <class T>
std::vector<T> padded_block(const SnapshotSeries& snapshots, std::vector<T> ParticleState::*field,
                            std::size_t snapshot_capacity, std::size_t particle_capacity, T fill) {
  std::vector<T> block(snapshot_capacity * particle_capacity, fill);
  for (std::size_t s = 0; s < snapshots.size(); ++s) {
    const std::vector<T>& values = snapshots.states[s].*field;
    std::copy(values.begin(), values.end(),
              block.begin() + static_cast<std::ptrdiff_t>(s * particle_capacity));
  }
  return block;
}

template <class T>
std::vector<T> padded_times(const std::vector<T>& values, std::size_t snapshot_capacity, T fill) {
  std::vector<T> row(snapshot_capacity, fill);
  std::copy(values.begin(), values.end(), row.begin());
  return row;
}

// Snapshot `s` of a block read from the store, cut to `particles`.
template <class T>
std::vector<T> slot(const std::vector<T>& block, std::size_t s, std::size_t particle_capacity,
                    std::size_t particles) {
  const auto first = block.begin() + static_cast<std::ptrdiff_t>(s * particle_capacity);
  return std::vector<T>(first, first + static_cast<std::ptrdiff_t>(particles));
}

}  // namespace

SnapshotTable SnapshotTable::create(const hdf5::Object& file, std::size_t shear_runs,
                                    std::size_t snapshots, std::size_t max_particles) {
  SnapshotTable table;
  const hdf5::Group group = hdf5::Group::create(file, store_layout::snapshots);
  const hdf5::Dataset runs = create_dimension_scale(group, schema::run_scale, shear_runs);
  const hdf5::Dataset snapshot_scale =
      create_dimension_scale(group, schema::snapshot_scale, snapshots);
  const hdf5::Dataset particle_scale =
      create_dimension_scale(group, schema::particle_scale, max_particles);
  for (std::size_t k = 0; k < table.times_.size(); ++k) {
    table.times_[k] =
        create_schema_dataset(group, schema::snapshot_times[k], {shear_runs, snapshots});
    hdf5::attach_dimension_scale(table.times_[k], runs, 0);
    hdf5::attach_dimension_scale(table.times_[k], snapshot_scale, 1);
  }
  const auto create = [&](const schema::Dataset& entry) {
    hdf5::Dataset dataset =
        create_schema_dataset(group, entry, {shear_runs, snapshots, max_particles});
    hdf5::attach_dimension_scale(dataset, runs, 0);
    hdf5::attach_dimension_scale(dataset, snapshot_scale, 1);
    hdf5::attach_dimension_scale(dataset, particle_scale, 2);
    return dataset;
  };
  for (std::size_t k = 0; k < table.fields_.size(); ++k) {
    table.fields_[k] = create(schema::particle_fields[k]);
  }
  table.contacts_ = create(schema::particle_fields.back());
  return table;
}

SnapshotTable SnapshotTable::open(const hdf5::Object& file) {
  SnapshotTable table;
  for (std::size_t k = 0; k < table.times_.size(); ++k) {
    table.times_[k] = hdf5::Dataset::open(file, path_of(schema::snapshot_times[k].name));
  }
  for (std::size_t k = 0; k < table.fields_.size(); ++k) {
    table.fields_[k] = hdf5::Dataset::open(file, path_of(store_layout::particle_fields[k]));
  }
  table.contacts_ = hdf5::Dataset::open(file, path_of(store_layout::contacts_field));
  return table;
}

bool SnapshotTable::exists(const hdf5::Object& file) {
  return hdf5::exists(file, store_layout::snapshots);
}

void SnapshotTable::write_scales(const hdf5::Object& file, std::size_t relaxations) {
  const hdf5::Group group = hdf5::Group::open(file, store_layout::snapshots);
  write_scale_values(hdf5::Dataset::open(group, std::string(schema::run_dimension)),
                     static_cast<std::int64_t>(relaxations));
  write_scale_values(hdf5::Dataset::open(group, std::string(schema::snapshot_dimension)), 0);
  write_scale_values(hdf5::Dataset::open(group, std::string(schema::particle_dimension)), 0);
}

std::size_t SnapshotTable::snapshot_capacity() const {
  return static_cast<std::size_t>(contacts_.dimensions().at(1));
}

std::size_t SnapshotTable::particle_capacity() const {
  return static_cast<std::size_t>(contacts_.dimensions().at(2));
}

void SnapshotTable::write(std::size_t shear_row, const SnapshotSeries& snapshots) const {
  if (snapshots.size() == 0) return;
  const std::size_t snapshot_slots = snapshot_capacity();
  const std::size_t particle_slots = particle_capacity();
  if (snapshots.size() > snapshot_slots || snapshots.states[0].size() > particle_slots) {
    throw std::logic_error(fmt::format(
        "{} snapshots of {} particles exceed the store's {} snapshots of {} particles per run",
        snapshots.size(), snapshots.states[0].size(), snapshot_slots, particle_slots));
  }
  times_[0].write_rows<std::int64_t>(
      shear_row, padded_times(snapshots.step, snapshot_slots, std::int64_t{-1}));
  times_[1].write_rows<double>(
      shear_row, padded_times(snapshots.strain, snapshot_slots, static_cast<double>(schema::nan)));
  times_[2].write_rows<double>(
      shear_row, padded_times(snapshots.time, snapshot_slots, static_cast<double>(schema::nan)));
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    fields_[k].write_rows<double>(
        shear_row, padded_block(snapshots, real_particle_fields[k], snapshot_slots, particle_slots,
                                static_cast<double>(schema::nan)));
  }
  contacts_.write_rows<std::int64_t>(
      shear_row, padded_block(snapshots, &ParticleState::contacts, snapshot_slots, particle_slots,
                              std::int64_t{-1}));
}

std::size_t SnapshotTable::count(std::size_t shear_row) const {
  const std::vector<std::int64_t> steps = times_[0].read_rows<std::int64_t>(shear_row, 1);
  return static_cast<std::size_t>(
      std::count_if(steps.begin(), steps.end(), [](std::int64_t step) { return step >= 0; }));
}

SnapshotSeries SnapshotTable::read(std::size_t shear_row, std::size_t particles) const {
  const std::size_t taken = count(shear_row);
  const std::size_t particle_slots = particle_capacity();
  SnapshotSeries snapshots;
  snapshots.step = times_[0].read_rows<std::int64_t>(shear_row, 1);
  snapshots.strain = times_[1].read_rows<double>(shear_row, 1);
  snapshots.time = times_[2].read_rows<double>(shear_row, 1);
  snapshots.step.resize(taken);
  snapshots.strain.resize(taken);
  snapshots.time.resize(taken);
  snapshots.states.resize(taken);
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    const std::vector<double> block = fields_[k].read_rows<double>(shear_row, 1);
    for (std::size_t s = 0; s < taken; ++s) {
      snapshots.states[s].*real_particle_fields[k] = slot(block, s, particle_slots, particles);
    }
  }
  const std::vector<std::int64_t> contacts = contacts_.read_rows<std::int64_t>(shear_row, 1);
  for (std::size_t s = 0; s < taken; ++s) {
    snapshots.states[s].contacts = slot(contacts, s, particle_slots, particles);
  }
  return snapshots;
}

}  // namespace orowan::engine
