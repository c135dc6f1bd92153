#pragma once
// Which contact law a simulation runs, and its name in checkpoints.
//
//   hertz_tsuji          frictionless Hertz with Tsuji damping (hertz_tsuji.hpp): mu_p = 0
//   hertz_mindlin_tsuji  Hertz-Mindlin with Tsuji damping and a Coulomb cap
//                        (hertz_mindlin_tsuji.hpp): mu_p > 0, or forced (tests)
// contact_laws.hpp turns the kind into the law's type.

#include <array>
#include <optional>
#include <string_view>

namespace orowan::kernel {

enum class ContactLawKind { hertz_tsuji, hertz_mindlin_tsuji };

struct ContactLawName {
  ContactLawKind kind;
  std::string_view name;
};
inline constexpr std::array<ContactLawName, 2> contact_law_names{{
    {ContactLawKind::hertz_tsuji, "hertz_tsuji"},
    {ContactLawKind::hertz_mindlin_tsuji, "hertz_mindlin_tsuji"},
}};

constexpr std::string_view contact_law_name(ContactLawKind kind) {
  for (const ContactLawName& entry : contact_law_names) {
    if (entry.kind == kind) return entry.name;
  }
  return "unknown";
}

// The kind named `name`, or nothing if no law has that name.
constexpr std::optional<ContactLawKind> parse_contact_law(std::string_view name) {
  for (const ContactLawName& entry : contact_law_names) {
    if (entry.name == name) return entry.kind;
  }
  return std::nullopt;
}

}  // namespace orowan::kernel
