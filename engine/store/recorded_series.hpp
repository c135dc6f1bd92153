#pragma once
// The observables a shear run records (store/recorded_series.hpp), in memory until the run ends
// (checkpoints carry it, so a resumed run keeps its early records). Which member of
// kernel::Observables fills which column is observable_columns.hpp, by name.

#include <array>

#include "kernel/observables.hpp"
#include "store/recorded_series.hpp"

namespace orowan::engine {

using store::observable_count;
using store::RecordedSeries;

// The values of one recording step in store_layout::observables order.
std::array<double, observable_count> observable_values(const kernel::Observables& observables);

// Appends the observables of one recording step to `series`.
inline void append(RecordedSeries& series, const kernel::Observables& observables) {
  series.append(observable_values(observables));
}

}  // namespace orowan::engine
