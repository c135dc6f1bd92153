#pragma once
// A run that blew up: when and why. The kernel stops advancing once it has one.

#include <string>

namespace orowan::kernel {

struct Failure {
  long step = 0;       // step of the phase at which it was detected
  std::string reason;  // e.g. "non-finite position", "overlap 0.61 d exceeds 0.5 d"
};

// Bounds of the blow-up detector.
//
// Overlap: at xi = d/2 the centres are one radius apart, the lever arm d/2 - xi/2 has halved
// and a sphere can touch second neighbours: the contact model no longer describes the pair.
// Flow stays well below it. A lower bound (0.25 d) is too close to real flow: with mu_p 0.3 at
// alpha 0.09 the jammed, stick-slip steady state reaches 0.28 d on its peaks (the (50,20)
// crystal at rate 1: max overlap 0.17-0.28 d over a strain of 3.5, sigma_yy steady, Z 5.9),
// and the study ran those runs to the end with LAMMPS. A run that blows up passes d/2 within a
// few steps.
struct HealthLimits {
  double max_overlap_fraction = 0.5;  // xi / d beyond which the contact is unphysical
  double min_coordination = 1.0;      // Z below which the contact network is lost
};

}  // namespace orowan::kernel
