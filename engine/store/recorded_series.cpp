#include "engine/store/recorded_series.hpp"

#include "engine/store/observable_columns.hpp"

namespace orowan::engine {

std::array<double, observable_count> observable_values(const kernel::Observables& observables) {
  std::array<double, observable_count> values{};
  for (std::size_t k = 0; k < observable_count; ++k)
    values[k] = observable_columns[k].value(observables);
  return values;
}

}  // namespace orowan::engine
