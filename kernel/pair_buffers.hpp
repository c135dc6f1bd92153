#pragma once
// The buffers of the pair loop (pair_loop.hpp): the per-pair scratch, the sums of recording
// steps, the outputs asked for. Sized here, before a loop runs, by baseline code: the loops are
// compiled once per instruction-set level (kernel_loops.cpp) and allocate nothing, so that no
// library code (std::vector's growth) is compiled into the AVX-512 object, where the linker
// could pick it for everyone (isa_namespace.hpp).

#include <cstddef>
#include <vector>

#include "contact_force_split.hpp"
#include "neighbor_list.hpp"

namespace orowan::kernel {

struct HalfKick;

// Sums over pairs made on recording steps (see observables.hpp for what they become).
struct PairSums {
  double virial_xx = 0.0, virial_yy = 0.0, virial_xy = 0.0, virial_yx = 0.0;  // sum w r_a F_b [J]
  double mobile_contacts = 0.0;  // sum over touching pairs of their mobile members
  double elastic_energy = 0.0;   // sum of the law's elastic energy over touching pairs [J]
  double max_overlap = 0.0;      // [m]
};

// Per-pair results of pass 1 (run order), reused from step to step.
struct PairScratch {
  std::vector<double> fx, fy, torque;
  std::vector<double> dx, dy, overlap;  // recording steps only
  std::vector<double> columns;          // staged laws: what a stage passes to the next
  // Energy mode: the normal parts of the pair force [N] and the Hertz energy [J].
  std::vector<double> elastic_x, elastic_y, damping_x, damping_y, elastic_energy;
};

// What an evaluation of the pair forces produces beyond the forces and torques on the particles.
struct PairLoopOutputs {
  PairSums* sums = nullptr;            // recording steps: the virial and contact sums
  const HalfKick* kick = nullptr;      // applied to the mobile particles once their forces are
                                       // summed (velocity Verlet's final half kick)
  ContactForceSplit* split = nullptr;  // energy mode: the force split of the energy balance
};

// What one evaluation writes: the law's capabilities (contact_law.hpp) and the outputs asked for.
struct PairLoopShape {
  bool history = false;          // Law::needs_history
  bool rotation = false;         // Law::needs_rotation
  std::size_t column_count = 0;  // Law::column_count of a staged law
  bool record = false;           // recording step: pair vectors and overlaps
  bool energy = false;           // energy mode: normal parts per pair, the force split
};

template <class Law>
PairLoopShape pair_loop_shape(bool record, bool energy) {
  PairLoopShape shape{.history = Law::needs_history,
                      .rotation = Law::needs_rotation,
                      .record = record,
                      .energy = energy};
  if constexpr (Law::needs_history) shape.column_count = Law::column_count;
  return shape;
}

// Pairs per block of a staged law: its columns (9 x 256 doubles, 18 KiB) stay in L1.
inline constexpr std::size_t stage_block = 256;

// Sizes the arrays an evaluation of `shape` over `list` writes (and, in the energy mode, the
// split of `particle_count` particles).
void size_pair_buffers(const PairLoopShape& shape, const NeighborList& list,
                       std::size_t particle_count, PairScratch& scratch, ContactForceSplit* split);

}  // namespace orowan::kernel
