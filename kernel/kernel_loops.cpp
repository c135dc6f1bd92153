// The hot loops of one instruction-set level, compiled once per level with
// -DOROWAN_KERNEL_ISA=<level> and that level's -march (kernel/CMakeLists.txt): everything
// instantiated here is in the namespace orowan::kernel::<level> (isa_namespace.hpp).
#ifndef OROWAN_KERNEL_ISA
#error "kernel_loops.cpp is compiled once per instruction-set level, with -DOROWAN_KERNEL_ISA"
#endif

#include "kernel_loops.hpp"

#include "hertz_mindlin_tsuji.hpp"
#include "hertz_mindlin_tsuji_exponential_damping.hpp"
#include "hertz_tsuji.hpp"
#include "pair_loop.hpp"
#include "velocity_verlet.hpp"

namespace orowan::kernel {
OROWAN_KERNEL_ISA_BEGIN
namespace {

void pair_forces(const ContactConstants& constants, bool frictional, const NeighborList& list,
                 Particles& particles, TangentialHistory& history, bool update_history,
                 PairScratch& scratch, const PairLoopOutputs& outputs) {
  if (frictional && constants.tangential_damping == TangentialDamping::exponential_stick_mode) {
    compute_pair_forces(HertzMindlinTsujiExponentialDamping{{constants}}, list, particles, history,
                        update_history, scratch, outputs);
  } else if (frictional) {
    compute_pair_forces(HertzMindlinTsuji{constants}, list, particles, history, update_history,
                        scratch, outputs);
  } else {
    compute_pair_forces(HertzTsuji{constants}, list, particles, history, update_history, scratch,
                        outputs);
  }
}

void contact_force_split(const ContactConstants& constants, bool frictional,
                         const NeighborList& list, const Particles& particles,
                         const TangentialHistory& history, TangentialHistory& updated,
                         PairScratch& scratch, ContactForceSplit& split) {
  if (frictional && constants.tangential_damping == TangentialDamping::exponential_stick_mode) {
    measure_contact_force_split(HertzMindlinTsujiExponentialDamping{{constants}}, list, particles,
                                history, updated, scratch, split);
  } else if (frictional) {
    measure_contact_force_split(HertzMindlinTsuji{constants}, list, particles, history, updated,
                                scratch, split);
  } else {
    measure_contact_force_split(HertzTsuji{constants}, list, particles, history, updated, scratch,
                                split);
  }
}

double kick_and_drift(Particles& particles, const HalfKick& kick, double time_step,
                      const NeighborList& list) {
  return half_kick_and_drift(particles, kick, time_step, list);
}

constexpr KernelLoops loops{.pair_forces = pair_forces,
                            .contact_force_split = contact_force_split,
                            .half_kick_and_drift = kick_and_drift};

}  // namespace
OROWAN_KERNEL_ISA_END

#define OROWAN_LOOPS_ENTRY_NAME(isa) isa##_kernel_loops
#define OROWAN_LOOPS_ENTRY(isa) OROWAN_LOOPS_ENTRY_NAME(isa)
// baseline_kernel_loops() or avx512_kernel_loops(): the one symbol of this object outside its
// namespace, declared in kernel_loops.hpp.
const KernelLoops& OROWAN_LOOPS_ENTRY(OROWAN_KERNEL_ISA)() {
  return OROWAN_KERNEL_ISA::loops;
}

}  // namespace orowan::kernel
