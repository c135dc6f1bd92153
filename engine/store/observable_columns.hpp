#pragma once
// The one map from kernel::Observables to the store's series columns, by name: each column of
// store_schema::series names the member of Observables it records. The table is checked against
// the schema at compile time (same names, same order), so a column added to the schema without
// an observable here, or inserted in another place, does not compile.

#include <array>
#include <cstddef>
#include <string_view>

#include "kernel/observables.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {

// One recorded column: the member of Observables behind it (a real, or the step count).
struct ObservableColumn {
  std::string_view name;
  double kernel::Observables::*real = nullptr;
  long kernel::Observables::*count = nullptr;  // set instead of `real` for the step

  constexpr double value(const kernel::Observables& observables) const {
    return real != nullptr ? observables.*real : static_cast<double>(observables.*count);
  }
};

namespace observable_members {
using O = kernel::Observables;
inline constexpr std::array columns = {
    ObservableColumn{"step", nullptr, &O::step},
    ObservableColumn{"strain", &O::strain},
    ObservableColumn{"sigma_xx", &O::sigma_xx},
    ObservableColumn{"sigma_yy", &O::sigma_yy},
    ObservableColumn{"sigma_xy", &O::sigma_xy},
    ObservableColumn{"sigma_yx", &O::sigma_yx},
    ObservableColumn{"coordination", &O::coordination},
    ObservableColumn{"coordination_deficit", &O::coordination_deficit},
    ObservableColumn{"kinetic_energy", &O::kinetic_energy},
    ObservableColumn{"elastic_energy", &O::elastic_energy},
    ObservableColumn{"wall_force_x", &O::wall_force_x},
    ObservableColumn{"wall_force_y", &O::wall_force_y},
    ObservableColumn{"wall_displacement", &O::wall_displacement},
    ObservableColumn{"max_overlap", &O::max_overlap},
    ObservableColumn{"rotational_kinetic_energy", &O::rotational_kinetic_energy},
    ObservableColumn{"dislocation_count", &O::dislocation_count},
    ObservableColumn{"core_size", &O::core_size},
    ObservableColumn{"core_x", &O::core_x},
    ObservableColumn{"core_y", &O::core_y},
};
}  // namespace observable_members

inline constexpr const auto& observable_columns = observable_members::columns;

// Every column of the schema has its observable, in the schema's order, and each names one
// member (exactly one of `real` and `count`).
constexpr bool matches_schema() {
  const auto& names = store_layout::observables;
  if (observable_columns.size() != names.size()) return false;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const ObservableColumn& column = observable_columns[k];
    if (column.name != names[k]) return false;
    if ((column.real == nullptr) == (column.count == nullptr)) return false;
  }
  return true;
}
static_assert(matches_schema(),
              "observable_columns must name every column of store_schema::series, in its order");

}  // namespace orowan::engine
