#pragma once
// Which frictional runs of a campaign integrate their stick contacts' spins beyond stability.
//
// kernel/stability.hpp: above dt_spin(alpha, e) the tangential damping rings the spins at the
// time step; the Coulomb cap keeps the run from blowing up, so the run completes, but its
// contacts slide where they should stick (mu_b biased; bench/accuracy.md). Such runs are
// accepted, as the study ran them, and `orowan plan` and `orowan run` say which they are.

#include <cstddef>
#include <string>
#include <vector>

#include "engine/campaign/campaign.hpp"

namespace orowan::engine {

struct SpinUnstableGroup {
  double alpha = 0.0;
  double restitution = 0.0;
  double bound = 0.0;          // dt_spin [s]
  std::size_t shear_runs = 0;  // frictional shear runs of the grid with this (alpha, e)
};

// Every (alpha, e) of the grid whose dt_spin is below the campaign's time step, if the grid
// has frictional runs (mu_p > 0); empty otherwise.
std::vector<SpinUnstableGroup> spin_unstable_groups(const Campaign& campaign);

// The warning for a person: engine/campaign/spin_warning.hpp.

}  // namespace orowan::engine
