#pragma once
// /results/series/<observable>: float64 [shear runs, records] (dimension scales `run`, `record`).
// Row = shear index (run row minus the number of relaxations), column = record; entries a run has
// not written stay NaN. A worker writes the rows of the run it holds, once, when the run ends.

#include <array>
#include <cstddef>

#include "engine/store/recorded_series.hpp"
#include "hdf5/dataset.hpp"

namespace orowan::engine {

class SeriesTable {
 public:
  static SeriesTable create(const hdf5::Object& file, std::size_t shear_runs, std::size_t records);
  static SeriesTable open(const hdf5::Object& file);
  // The values of the scales `run` (run rows: relaxations + shear index) and `record`; one rank
  // writes them once, after create.
  static void write_scales(const hdf5::Object& file, std::size_t relaxations);

  std::size_t record_capacity() const;
  void write(std::size_t shear_row, const RecordedSeries& series) const;
  RecordedSeries read(std::size_t shear_row, std::size_t length) const;

 private:
  std::array<hdf5::Dataset, observable_count> columns_;
};

}  // namespace orowan::engine
