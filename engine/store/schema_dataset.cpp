#include "engine/store/schema_dataset.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace orowan::engine {

using store_schema::Type;

namespace {

// A dataset of numbers of any rank, filled with `fill` (as hdf5::create_column and
// create_matrix make ranks 1 and 2).
template <class T>
hdf5::Dataset create_numbers(const hdf5::Object& group, const std::string& name,
                             const hdf5::Dimensions& dimensions, T fill) {
  return hdf5::Dataset::create(group, name, hdf5::native_type<T>(), dimensions,
                               hdf5::contiguous_dataset_creation(hdf5::native_type<T>(), &fill));
}

}  // namespace

hdf5::Dataset create_schema_dataset(const hdf5::Object& group, const store_schema::Dataset& entry,
                                    const hdf5::Dimensions& dimensions) {
  const std::string name(entry.name);
  const hsize_t rows = dimensions.at(0);
  const bool matrix = dimensions.size() == 2;
  hdf5::Dataset dataset;
  if (dimensions.size() > 2) {  // the snapshots' [run, snapshot, particle]
    switch (entry.type) {
      case Type::int64:
        dataset = create_numbers(group, name, dimensions, static_cast<std::int64_t>(entry.fill));
        break;
      case Type::float64:
        dataset = create_numbers(group, name, dimensions, entry.fill);
        break;
      default:
        throw std::logic_error("only int64 and float64 datasets of rank 3 are part of the store");
    }
    write_schema_attributes(dataset, entry);
    return dataset;
  }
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
  if (entry.flag_meanings.empty()) return;
  // CF conventions: flag_values of the dataset's own type, one per word of flag_meanings.
  if (entry.type != Type::int8)
    throw std::logic_error("flag_meanings are for int8 columns of codes only");
  std::vector<std::int8_t> codes(store_schema::flag_count(entry.flag_meanings));
  std::iota(codes.begin(), codes.end(), std::int8_t{0});
  hdf5::write_array_attribute(dataset, "flag_values", codes);
  hdf5::write_attribute(dataset, "flag_meanings", std::string(entry.flag_meanings));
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
