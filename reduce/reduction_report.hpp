#pragma once
// The reduction as text for the terminal: the reduced table (up to `max_table_rows` runs; the
// CSV has them all), the plateau and empirical fits beside the study's values, and the
// collapse qualities of v_d/v_s and I.

#include <cstddef>
#include <string>

#include "reduce/reduction.hpp"

namespace orowan::reduce {

std::string format_report(const Reduction& reduction, std::size_t max_table_rows = 60);

}  // namespace orowan::reduce
