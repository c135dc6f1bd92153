#include "engine/store/schema_dataset.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace orowan::engine {

using store_schema::Type;

hdf5::Dataset create_schema_dataset(const hdf5::Object& group, const store_schema::Dataset& entry,
                                    const hdf5::Dimensions& dimensions) {
  const std::string name(entry.name);
  const hsize_t rows = dimensions.at(0);
  const bool matrix = dimensions.size() == 2;
  hdf5::Dataset dataset;
  switch (entry.type) {
    case Type::int8: {
      const auto fill = static_cast<std::int8_t>(entry.fill);
      dataset = matrix ? hdf5::create_matrix(group, name, rows, dimensions[1], fill)
                       : hdf5::create_column(group, name, rows, fill);
      break;
    }
    case Type::int64: {
      const auto fill = static_cast<std::int64_t>(entry.fill);
      dataset = matrix ? hdf5::create_matrix(group, name, rows, dimensions[1], fill)
                       : hdf5::create_column(group, name, rows, fill);
      break;
    }
    case Type::float64:
      dataset = matrix ? hdf5::create_matrix(group, name, rows, dimensions[1], entry.fill)
                       : hdf5::create_column(group, name, rows, entry.fill);
      break;
    case Type::string:
      if (matrix) throw std::logic_error("string matrices are not part of the store");
      dataset = hdf5::create_string_column(group, name, rows, entry.width);
      break;
  }
  write_schema_attributes(dataset, entry);
  return dataset;
}

void write_schema_attributes(const hdf5::Object& dataset, const store_schema::Dataset& entry) {
  hdf5::write_attribute(dataset, "units", std::string(entry.units));
  hdf5::write_attribute(dataset, "long_name", std::string(entry.long_name));
  hdf5::write_attribute(dataset, "description", std::string(entry.description));
}

hdf5::Dataset create_dimension_scale(const hdf5::Object& group, const store_schema::Dataset& entry,
                                     hsize_t size) {
  hdf5::Dataset scale = create_schema_dataset(group, entry, {size});
  hdf5::make_dimension_scale(scale, std::string(entry.name));
  return scale;
}

void write_scale_values(const hdf5::Dataset& scale, std::int64_t first) {
  std::vector<std::int64_t> values(static_cast<std::size_t>(scale.row_count()));
  std::iota(values.begin(), values.end(), first);
  scale.write<std::int64_t>(values);
}

}  // namespace orowan::engine
