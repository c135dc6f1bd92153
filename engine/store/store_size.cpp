#include "engine/store/store_size.hpp"

#include <span>

#include "store/store_schema.hpp"

namespace orowan::engine {

namespace {

std::uint64_t element_bytes(const store_schema::Dataset& dataset) {
  switch (dataset.type) {
    case store_schema::Type::int8:
      return 1;
    case store_schema::Type::string:
      return dataset.width;
    default:
      return 8;  // int64, float64
  }
}

// Bytes of one row (one element of every dataset) of a table.
template <class Table>
std::uint64_t row_bytes(const Table& table) {
  std::uint64_t bytes = 0;
  for (const store_schema::Dataset& dataset : table) bytes += element_bytes(dataset);
  return bytes;
}

}  // namespace

std::uint64_t expected_store_bytes(const StoreShape& shape) {
  const std::uint64_t runs = shape.runs();
  const std::uint64_t run_tables =
      runs * (row_bytes(store_schema::run_parameters) + row_bytes(store_schema::run_state) +
              row_bytes(store_schema::provenance_runs) +
              row_bytes(store_schema::provenance_phase_seconds));
  const std::uint64_t series = static_cast<std::uint64_t>(shape.shear_runs) * shape.records *
                               row_bytes(store_schema::series);
  const std::uint64_t states = static_cast<std::uint64_t>(shape.relaxations + shape.shear_runs) *
                               shape.max_particles * row_bytes(store_schema::particle_fields);
  const std::uint64_t snapshots = static_cast<std::uint64_t>(shape.shear_runs) * shape.snapshots *
                                  (row_bytes(store_schema::snapshot_times) +
                                   shape.max_particles * row_bytes(store_schema::particle_fields));
  return run_tables + series + states + snapshots;
}

}  // namespace orowan::engine
