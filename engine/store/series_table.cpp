#include "engine/store/series_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/store/schema_dataset.hpp"

namespace orowan::engine {
namespace {

std::string column_path(std::size_t k) {
  return fmt::format("{}/{}", store_layout::series, store_layout::observables[k]);
}

}  // namespace

SeriesTable SeriesTable::create(const hdf5::Object& file, std::size_t shear_runs,
                                std::size_t records) {
  SeriesTable table;
  const hdf5::Group group = hdf5::Group::create(file, store_layout::series);
  const hdf5::Dataset runs = create_dimension_scale(group, store_schema::run_scale, shear_runs);
  const hdf5::Dataset record_scale =
      create_dimension_scale(group, store_schema::record_scale, records);
  for (std::size_t k = 0; k < observable_count; ++k) {
    table.columns_[k] =
        create_schema_dataset(group, store_schema::series[k], {shear_runs, records});
    hdf5::attach_dimension_scale(table.columns_[k], runs, 0);
    hdf5::attach_dimension_scale(table.columns_[k], record_scale, 1);
  }
  return table;
}

SeriesTable SeriesTable::open(const hdf5::Object& file) {
  SeriesTable table;
  for (std::size_t k = 0; k < observable_count; ++k) {
    table.columns_[k] = hdf5::Dataset::open(file, column_path(k));
  }
  return table;
}

void SeriesTable::write_scales(const hdf5::Object& file, std::size_t relaxations) {
  const hdf5::Group group = hdf5::Group::open(file, store_layout::series);
  write_scale_values(hdf5::Dataset::open(group, std::string(store_schema::run_dimension)),
                     static_cast<std::int64_t>(relaxations));
  write_scale_values(hdf5::Dataset::open(group, std::string(store_schema::record_dimension)), 0);
}

std::size_t SeriesTable::record_capacity() const {
  return static_cast<std::size_t>(columns_[0].dimensions().at(1));
}

void SeriesTable::write(std::size_t shear_row, const RecordedSeries& series) const {
  if (series.size() == 0) return;
  if (series.size() > record_capacity()) {
    throw std::logic_error(fmt::format("series of {} records exceeds the store's {} per run",
                                       series.size(), record_capacity()));
  }
  for (std::size_t k = 0; k < observable_count; ++k) {
    columns_[k].write_row_part<double>(shear_row, 0, series.columns[k]);
  }
}

RecordedSeries SeriesTable::read(std::size_t shear_row, std::size_t length) const {
  RecordedSeries series;
  for (std::size_t k = 0; k < observable_count; ++k) {
    std::vector<double> row = columns_[k].read_rows<double>(shear_row, 1);
    row.resize(length);
    series.columns[k] = std::move(row);
  }
  return series;
}

}  // namespace orowan::engine
