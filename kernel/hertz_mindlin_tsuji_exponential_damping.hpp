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

  // The whole law for one pair: both stages in a row, with this law's stage 1.
  PairOutput evaluate(const PairInput& k, bool update_history) const {
    return evaluate_both_stages(*this, k, update_history);
  }
};
static_assert(ContactLaw<HertzMindlinTsujiExponentialDamping>);

OROWAN_KERNEL_ISA_END
}  // namespace orowan::kernel
