#pragma once
// Reads what the reducer needs from a store (docs/store.md): the material of the campaign, the
// run table's shear runs and their recorded series. Serial and read-only: the reducer runs
// after the campaign (or on a copy of a running one; HDF5_USE_FILE_LOCKING=FALSE).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "hdf5/file.hpp"
#include "kernel/material.hpp"
#include "reduce/shear_run.hpp"

namespace orowan::reduce {

struct StoreRunCounts {
  std::size_t relaxations = 0;
  std::size_t shear_done = 0, shear_pending = 0, shear_running = 0, shear_failed = 0;
};

class StoreReader {
 public:
  // The material of a store written before /campaign held it as attributes, from the campaign
  // YAML kept in the store (`where` names it for error messages). The reducer has no YAML
  // parser of its own: `orowan reduce` passes the engine's.
  using LegacyMaterial =
      std::function<kernel::Material(const std::string& yaml, const std::string& where)>;

  // Opens `path` read-only; throws hdf5::Error or std::runtime_error naming the store and what
  // is missing if it is not an orowan store.
  explicit StoreReader(const std::string& path, const LegacyMaterial& legacy_material = {});

  const std::string& path() const { return path_; }
  const kernel::Material& material() const { return material_; }
  const StoreRunCounts& counts() const { return counts_; }
  // The shear runs whose status is done and that recorded at least 2 values, in run order.
  const std::vector<ShearRun>& done_shear_runs() const { return done_; }
  // The first `records` (the run's series_length) values of the run's recorded series.
  RecordedSeries series(const ShearRun& run) const;
  std::size_t series_length(const ShearRun& run) const { return lengths_.at(run.shear_row); }

 private:
  std::string path_;
  hdf5::File file_;
  kernel::Material material_;
  StoreRunCounts counts_;
  std::vector<ShearRun> done_;
  std::vector<std::size_t> lengths_;  // series_length per shear row
};

}  // namespace orowan::reduce
