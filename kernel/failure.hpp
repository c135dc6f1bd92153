#pragma once
// A run that blew up: when and why. The kernel stops advancing once it has one.

#include <string>

namespace orowan::kernel {

struct Failure {
  long step = 0;       // step of the phase at which it was detected
  std::string reason;  // e.g. "non-finite position", "overlap 0.31 d exceeds 0.25 d"
};

// Bounds of the blow-up detector.
struct HealthLimits {
  double max_overlap_fraction = 0.25;  // xi / d beyond which the contact is unphysical
  double min_coordination = 1.0;       // Z below which the contact network is lost
};

}  // namespace orowan::kernel
