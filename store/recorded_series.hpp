#pragma once
// The recorded series of one shear run: one column per observable of the store
// (store_layout::observables, the order of /results/series/<name>), one entry per record. The
// one series type of orowan: the engine records into it and carries it in checkpoints, the
// reducer reads a run's series into it, the benchmarks measure with it.
//
// Columns are reached by their store name, checked at compile time (`series.strain()`), or at
// run time (`series.column("sigma_xy")`).

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "store/store_layout.hpp"

namespace orowan::store {

inline constexpr std::size_t observable_count = store_layout::observables.size();

// Index of the observable `name` in store_layout::observables; not one: a compile-time error.
consteval std::size_t observable_index(std::string_view name) {
  const auto& names = store_layout::observables;
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return k;
  throw "not an observable of store_layout::observables";
}

// A named column of the series (both constnesses): `strain()` is columns[index of "strain"].
#define OROWAN_SERIES_COLUMN(name)           \
  std::vector<double>& name() {              \
    return columns[observable_index(#name)]; \
  }                                          \
  const std::vector<double>& name() const {  \
    return columns[observable_index(#name)]; \
  }

struct RecordedSeries {
  std::array<std::vector<double>, observable_count> columns;

  // Records held (every column has as many entries).
  std::size_t size() const { return columns[observable_index("strain")].size(); }

  // Appends one record, its values in store_layout::observables order.
  void append(const std::array<double, observable_count>& values) {
    for (std::size_t k = 0; k < observable_count; ++k) columns[k].push_back(values[k]);
  }

  // The column of an observable by its store name; throws std::out_of_range for another name.
  const std::vector<double>& column(std::string_view name) const {
    const auto& names = store_layout::observables;
    const auto found = std::find(names.begin(), names.end(), name);
    if (found == names.end())
      throw std::out_of_range("no recorded observable '" + std::string(name) + "'");
    return columns[static_cast<std::size_t>(found - names.begin())];
  }

  OROWAN_SERIES_COLUMN(step)
  OROWAN_SERIES_COLUMN(strain)
  OROWAN_SERIES_COLUMN(sigma_xx)
  OROWAN_SERIES_COLUMN(sigma_yy)
  OROWAN_SERIES_COLUMN(sigma_xy)
  OROWAN_SERIES_COLUMN(sigma_yx)
  OROWAN_SERIES_COLUMN(coordination)
  OROWAN_SERIES_COLUMN(coordination_deficit)
  OROWAN_SERIES_COLUMN(kinetic_energy)
  OROWAN_SERIES_COLUMN(elastic_energy)
  OROWAN_SERIES_COLUMN(wall_force_x)
  OROWAN_SERIES_COLUMN(wall_force_y)
  OROWAN_SERIES_COLUMN(wall_displacement)
  OROWAN_SERIES_COLUMN(max_overlap)
  OROWAN_SERIES_COLUMN(rotational_kinetic_energy)
  OROWAN_SERIES_COLUMN(dislocation_count)
  OROWAN_SERIES_COLUMN(core_size)
  OROWAN_SERIES_COLUMN(core_x)
  OROWAN_SERIES_COLUMN(core_y)
};

#undef OROWAN_SERIES_COLUMN

}  // namespace orowan::store
