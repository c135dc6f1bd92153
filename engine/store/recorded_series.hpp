#pragma once
// The observables a shear run records, one column per store_layout::observables entry, in
// memory until the run ends (checkpoints carry it, so a resumed run keeps its early records).

#include <array>
#include <cstddef>
#include <vector>

#include "store/store_layout.hpp"
#include "kernel/observables.hpp"

namespace orowan::engine {

inline constexpr std::size_t observable_count = store_layout::observables.size();

// The values of one recording step in store_layout::observables order (the one place that maps
// kernel::Observables to the store's names).
std::array<double, observable_count> observable_values(const kernel::Observables& observables);

struct RecordedSeries {
  std::array<std::vector<double>, observable_count> columns;

  void append(const kernel::Observables& observables);
  std::size_t size() const { return columns[0].size(); }
};

}  // namespace orowan::engine
