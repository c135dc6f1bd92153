#include "engine/store/state_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "engine/store/schema_dataset.hpp"

namespace orowan::engine {
namespace {

// The float64 fields of a (const or mutable) state in store_layout::particle_fields order.
template <class State>
auto fields_of(State& state) {
  const std::array fields = {&state.x, &state.y, &state.vx, &state.vy, &state.omega};
  static_assert(fields.size() == store_layout::particle_fields.size());
  return fields;
}

}  // namespace

StateTable StateTable::create(const hdf5::Object& file, const std::string& group, std::size_t rows,
                              std::size_t max_particles) {
  StateTable table;
  const hdf5::Group location = hdf5::Group::create(file, group);
  const hdf5::Dataset runs = create_dimension_scale(location, store_schema::run_scale, rows);
  const hdf5::Dataset particles =
      create_dimension_scale(location, store_schema::particle_scale, max_particles);
  const auto create = [&](const store_schema::Dataset& entry) {
    hdf5::Dataset dataset = create_schema_dataset(location, entry, {rows, max_particles});
    hdf5::attach_dimension_scale(dataset, runs, 0);
    hdf5::attach_dimension_scale(dataset, particles, 1);
    return dataset;
  };
  for (std::size_t k = 0; k < table.fields_.size(); ++k) {
    table.fields_[k] = create(store_schema::particle_fields[k]);
  }
  table.contacts_ = create(store_schema::particle_fields.back());
  return table;
}

StateTable StateTable::open(const hdf5::Object& file, const std::string& group) {
  StateTable table;
  for (std::size_t k = 0; k < table.fields_.size(); ++k) {
    table.fields_[k] =
        hdf5::Dataset::open(file, fmt::format("{}/{}", group, store_layout::particle_fields[k]));
  }
  table.contacts_ =
      hdf5::Dataset::open(file, fmt::format("{}/{}", group, store_layout::contacts_field));
  return table;
}

void StateTable::write_scales(const hdf5::Object& file, const std::string& group,
                              std::size_t first_run_row) {
  const hdf5::Group location = hdf5::Group::open(file, group);
  write_scale_values(hdf5::Dataset::open(location, std::string(store_schema::run_dimension)),
                     static_cast<std::int64_t>(first_run_row));
  write_scale_values(hdf5::Dataset::open(location, std::string(store_schema::particle_dimension)),
                     0);
}

std::size_t StateTable::particle_capacity() const {
  return static_cast<std::size_t>(contacts_.dimensions().at(1));
}

void StateTable::write(std::size_t row, const ParticleState& state) const {
  if (state.size() > particle_capacity()) {
    throw std::logic_error(fmt::format("{} particles exceed the store's {} per run", state.size(),
                                       particle_capacity()));
  }
  const auto values = fields_of(state);
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    fields_[k].write_row_part<double>(row, 0, *values[k]);
  }
  contacts_.write_row_part<std::int64_t>(row, 0, state.contacts);
}

ParticleState StateTable::read(std::size_t row, std::size_t particles) const {
  ParticleState state;
  const auto destinations = fields_of(state);
  for (std::size_t k = 0; k < fields_.size(); ++k) {
    std::vector<double> values = fields_[k].read_rows<double>(row, 1);
    values.resize(particles);
    *destinations[k] = std::move(values);
  }
  std::vector<std::int64_t> contacts = contacts_.read_rows<std::int64_t>(row, 1);
  contacts.resize(particles);
  state.contacts = std::move(contacts);
  return state;
}

}  // namespace orowan::engine
