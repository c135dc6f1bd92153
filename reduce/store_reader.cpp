#include "store_reader.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "hdf5/dataset.hpp"
#include "hdf5/error.hpp"
#include "hdf5/object.hpp"
#include "hdf5/property_list.hpp"
#include "store/store_layout.hpp"

namespace orowan::reduce {

namespace layout = store_layout;

namespace {

template <class T>
std::vector<T> column(const hdf5::Group& table, const std::string& name, std::size_t rows,
                      const std::string& store) {
  if (!hdf5::exists(table, name))
    throw std::runtime_error(
        fmt::format("{}: {}/{} is missing (see docs/store.md)", store, layout::runs, name));
  std::vector<T> values = hdf5::read_vector<T>(table, name);
  if (values.size() != rows)
    throw std::runtime_error(fmt::format("{}: {}/{} has {} rows, the run table {}", store,
                                         layout::runs, name, values.size(), rows));
  return values;
}

void require(const hdf5::File& file, const std::string& path, const std::string& store) {
  if (!hdf5::exists(file, path))
    throw std::runtime_error(fmt::format(
        "{}: {} is missing: not an orowan store, or one written before its campaign started "
        "(see docs/store.md)",
        store, path));
}

// The campaign's material, as validated when the campaign ran (its time step was judged then
// too, so nothing is checked again here).
kernel::Material read_material(const hdf5::File& file, const std::string& store,
                               const StoreReader::LegacyMaterial& legacy_material) {
  namespace attribute = layout::campaign_attribute;
  const hdf5::Group campaign = hdf5::Group::open(file, layout::campaign);
  if (hdf5::has_attribute(campaign, attribute::density)) {
    kernel::Material material;
    material.density = hdf5::read_real_attribute(campaign, attribute::density);
    material.diameter = hdf5::read_real_attribute(campaign, attribute::diameter);
    material.youngs_modulus = hdf5::read_real_attribute(campaign, attribute::youngs_modulus);
    material.poisson_ratio = hdf5::read_real_attribute(campaign, attribute::poisson_ratio);
    return material;
  }
  if (!legacy_material)
    throw std::runtime_error(fmt::format(
        "{}: {} has no material attributes (a store from an earlier orowan): reduce it with "
        "`orowan reduce`, which reads the material from {}",
        store, layout::campaign, layout::campaign_yaml));
  const std::string yaml = hdf5::Dataset::open(file, layout::campaign_yaml).read_string();
  return legacy_material(yaml, store + ":" + layout::campaign_yaml);
}

}  // namespace

StoreReader::StoreReader(const std::string& path, const LegacyMaterial& legacy_material)
    : path_(path),
      file_(hdf5::File::open(path, hdf5::File::Mode::read_only, hdf5::serial_file_access())) {
  require(file_, layout::campaign_yaml, path);
  require(file_, layout::runs, path);
  require(file_, layout::series, path);

  material_ = read_material(file_, path, legacy_material);

  const hdf5::Group table = hdf5::Group::open(file_, layout::runs);
  const std::vector<std::string> ids = hdf5::Dataset::open(table, "id").read_strings();
  const std::size_t rows = ids.size();
  const auto kind = column<std::int64_t>(table, "kind", rows, path);
  const auto cells_x = column<std::int64_t>(table, "N_x", rows, path);
  const auto cell_rows = column<std::int64_t>(table, "N_y", rows, path);
  const auto alpha = column<double>(table, "alpha", rows, path);
  const auto shear_rate = column<double>(table, "shear_rate", rows, path);
  const auto friction = column<double>(table, "friction", rows, path);
  const auto restitution = column<double>(table, "restitution", rows, path);
  const auto lattice_spacing = column<double>(table, "b", rows, path);
  const auto dislocation_speed = column<double>(table, "v_d", rows, path);
  const auto sound_speed = column<double>(table, "v_s", rows, path);
  const auto mobile_count = column<std::int64_t>(table, "N", rows, path);
  const auto time_step = column<double>(table, "time_step", rows, path);
  const auto length = column<double>(table, "L", rows, path);
  const auto height = column<double>(table, "H", rows, path);
  const auto status = column<std::int64_t>(table, "status", rows, path);
  const auto series_length = column<std::int64_t>(table, "series_length", rows, path);

  const auto is_relaxation = [&](std::size_t row) {
    return kind[row] == static_cast<std::int64_t>(layout::RunKind::relaxation);
  };
  for (std::size_t row = 0; row < rows; ++row)
    if (is_relaxation(row)) ++counts_.relaxations;
  for (std::size_t row = 0; row < rows; ++row) {
    if (is_relaxation(row)) continue;
    if (row < counts_.relaxations)
      throw std::runtime_error(fmt::format(
          "{}: run table row {} is a shear run before the last relaxation (relaxations come "
          "first, docs/store.md)",
          path, row));
    const std::size_t shear_row = row - counts_.relaxations;
    lengths_.push_back(static_cast<std::size_t>(std::max<std::int64_t>(series_length[row], 0)));
    switch (static_cast<layout::RunStatus>(status[row])) {
      case layout::RunStatus::pending:
        ++counts_.shear_pending;
        continue;
      case layout::RunStatus::running:
        ++counts_.shear_running;
        continue;
      case layout::RunStatus::failed:
        ++counts_.shear_failed;
        continue;
      case layout::RunStatus::done:
        ++counts_.shear_done;
        break;
      default:
        throw std::runtime_error(fmt::format("{}: run table row {} has status {}: expected 0..3",
                                             path, row, status[row]));
    }
    if (lengths_.back() < 2) {
      spdlog::warn("{}: run {} is done but recorded {} value(s): left out", path, ids[row],
                   lengths_.back());
      continue;
    }
    ShearRun run;
    run.id = ids[row];
    run.run_row = row;
    run.shear_row = shear_row;
    run.cells_x = static_cast<int>(cells_x[row]);
    run.rows = static_cast<int>(cell_rows[row]);
    run.alpha = alpha[row];
    run.shear_rate = shear_rate[row];
    run.friction = friction[row];
    run.restitution = restitution[row];
    run.lattice_spacing = lattice_spacing[row];
    run.dislocation_speed = dislocation_speed[row];
    run.sound_speed = sound_speed[row];
    run.mobile_count = static_cast<long>(mobile_count[row]);
    run.time_step = time_step[row];
    run.length = length[row];
    run.height = height[row];
    run.depth = material_.diameter;
    done_.push_back(run);
  }
}

RecordedSeries StoreReader::series(const ShearRun& run) const {
  const hdf5::Group group = hdf5::Group::open(file_, layout::series);
  const std::size_t length = lengths_.at(run.shear_row);
  const auto row = [&](const std::string& name) {
    // Stores of format 1 lack the newer observables: NaN, i.e. not measured.
    if (!hdf5::exists(group, name)) return std::vector<double>(length, std::nan(""));
    const hdf5::Dataset dataset = hdf5::Dataset::open(group, name);
    if (length > dataset.row_size())
      throw std::runtime_error(fmt::format("{}: run {} claims {} records, {}/{} holds {}", path_,
                                           run.id, length, layout::series, name,
                                           dataset.row_size()));
    std::vector<double> values = dataset.read_rows<double>(run.shear_row, 1);
    values.resize(length);
    return values;
  };
  RecordedSeries series;
  for (std::size_t k = 0; k < store::observable_count; ++k)
    series.columns[k] = row(std::string(layout::observables[k]));
  return series;
}

}  // namespace orowan::reduce
