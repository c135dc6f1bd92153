#pragma once
// The kernel's hot loops as a table of functions: one table per instruction-set level, each
// from its own compilation of kernel_loops.cpp (isa_namespace.hpp); kernel_path.hpp says which
// one a process uses. What is in it is what the +28% (frictionless) and +39% (frictional) of
// an x86-64-v4 build came from: the pair loop (~85% of a step) and the kick and drift.
// The buffers are sized by the caller (pair_buffers.hpp): these functions allocate nothing.

#include "contact_constants.hpp"
#include "contact_force_split.hpp"
#include "neighbor_list.hpp"
#include "pair_buffers.hpp"
#include "particles.hpp"
#include "tangential_history.hpp"
#include "velocity_verlet.hpp"

namespace orowan::kernel {

struct KernelLoops {
  // compute_pair_forces (pair_loop.hpp) with the frictional law (HertzMindlinTsuji, or
  // HertzMindlinTsujiExponentialDamping if constants.tangential_damping says so) or the
  // frictionless one (HertzTsuji).
  void (*pair_forces)(const ContactConstants& constants, bool frictional, const NeighborList& list,
                      Particles& particles, TangentialHistory& history, bool update_history,
                      PairScratch& scratch, const PairLoopOutputs& outputs);
  // measure_contact_force_split (pair_loop.hpp); `updated` is a copy of `history` it may change.
  void (*contact_force_split)(const ContactConstants& constants, bool frictional,
                              const NeighborList& list, const Particles& particles,
                              const TangentialHistory& history, TangentialHistory& updated,
                              PairScratch& scratch, ContactForceSplit& split);
  // half_kick_and_drift (velocity_verlet.hpp).
  double (*half_kick_and_drift)(Particles& particles, const HalfKick& kick, double time_step,
                                const NeighborList& list);
};

// The table of each compiled level (kernel_loops.cpp); kernel_path.hpp chooses between them.
const KernelLoops& baseline_kernel_loops();
const KernelLoops& avx512_kernel_loops();  // only in builds with OROWAN_AVX512_PATH

}  // namespace orowan::kernel
