#pragma once
// The state the LAMMPS cross-checks start from: the default bicrystal ((100,40), alpha 0.05,
// e 0.4) relaxed by orowan at mu_p = 0, built once per test process.

#include "kernel/simulation.hpp"

namespace orowan::testing {

// Relaxation length: long enough for the lattice to settle into its dislocated state and for
// the contacts to carry the confining stress, short enough for CI (each test is its own
// process under ctest, and each relaxes once).
inline constexpr long cross_check_relaxation_steps = 20000;

const kernel::Simulation& relaxed_crystal();

}  // namespace orowan::testing
