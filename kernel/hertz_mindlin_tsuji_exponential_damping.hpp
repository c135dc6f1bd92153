#pragma once
// The Hertz-Mindlin-Tsuji law (hertz_mindlin_tsuji.hpp) with the tangential damping integrated
// exponentially in the stick spin mode (tangential_damping.hpp, exponential_stick_mode): stage
// 1 leaves eta_t = eta (1 - exp(-a)) / a, a = 30 eta dt / m, in the damping column, which only
// stage 2's tangential force and history reset read (the normal force of stage 1 keeps eta).
// Everything else is the LAMMPS law, to the bit.

#include <cstddef>

#include "contact_law.hpp"
#include "hertz_mindlin_tsuji.hpp"
#include "isa_namespace.hpp"
#include "stage_columns.hpp"
#include "tangential_damping.hpp"

namespace orowan::kernel {
OROWAN_KERNEL_ISA_BEGIN

struct HertzMindlinTsujiExponentialDamping : HertzMindlinTsuji {
  // Stage 1, then the damping column scaled.
  template <bool Energy = false, class Columns>
  void contact(const PairInput& k, Columns column, std::size_t p) const {
    HertzMindlinTsuji::contact<Energy>(k, column, p);
    const double eta = column(damping, p);
    column(damping, p) =
        eta * exponential_damping_factor(constants.stick_mode_step_per_damping * eta);
  }

  // The whole law for one pair: both stages in a row (as HertzMindlinTsuji::evaluate).
  PairOutput evaluate(const PairInput& k, bool update_history) const {
    double values[column_count];
    const StageColumns<1> column{values};
    contact<true>(k, column, 0);
    double hx = k.history_x, hy = k.history_y;
    PairOutput out = update_history ? tangential<true, true>(column, 0, hx, hy)
                                    : tangential<false, true>(column, 0, hx, hy);
    out.history_x = hx;
    out.history_y = hy;
    return out;
  }
};
static_assert(ContactLaw<HertzMindlinTsujiExponentialDamping>);

OROWAN_KERNEL_ISA_END
}  // namespace orowan::kernel
