#pragma once
// The contact law of each ContactLawKind (contact_law_kind.hpp): the one place that turns the
// kind a simulation holds into the type of its law.

#include "contact_constants.hpp"
#include "contact_law_kind.hpp"
#include "hertz_mindlin_tsuji.hpp"
#include "hertz_mindlin_tsuji_exponential_damping.hpp"
#include "hertz_tsuji.hpp"
#include "isa_namespace.hpp"

namespace orowan::kernel {
OROWAN_KERNEL_ISA_BEGIN

// `action(law)` with the law of `kind` made from `constants`; returns what it returns.
template <class Action>
decltype(auto) with_contact_law(ContactLawKind kind, const ContactConstants& constants,
                                Action&& action) {
  if (kind == ContactLawKind::hertz_mindlin_tsuji) {
    // The opt-in damping scheme of stick contacts (tangential_damping.hpp) is the same law with
    // its tangential damping rescaled; the default is LAMMPS's.
    if (constants.tangential_damping == TangentialDamping::exponential_stick_mode) {
      return action(HertzMindlinTsujiExponentialDamping{{constants}});
    }
    return action(HertzMindlinTsuji{constants});
  }
  return action(HertzTsuji{constants});
}

// The capabilities of the law of `kind` (contact_law.hpp).
inline bool needs_history(ContactLawKind kind) {
  return with_contact_law(kind, {}, []<class Law>(const Law&) { return Law::needs_history; });
}
inline bool needs_rotation(ContactLawKind kind) {
  return with_contact_law(kind, {}, []<class Law>(const Law&) { return Law::needs_rotation; });
}

OROWAN_KERNEL_ISA_END
}  // namespace orowan::kernel
