#pragma once
// What a staged contact law passes from one stage to the next (hertz_mindlin_tsuji.hpp), for a
// block of pairs: one column per quantity, column `field` of row `row` at
// data[field * Rows + row]. Rows is a compile-time constant, so every column is a fixed offset
// from one base address: the vectorised stages need one register for all of them.

#include <cstddef>

#include "isa_namespace.hpp"

namespace orowan::kernel {
OROWAN_KERNEL_ISA_BEGIN

template <std::size_t Rows>
struct StageColumns {
  double* data;
  double& operator()(std::size_t field, std::size_t row) const { return data[field * Rows + row]; }
};

OROWAN_KERNEL_ISA_END
}  // namespace orowan::kernel
