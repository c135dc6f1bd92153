#pragma once
// The one generic pair loop: owns the memory traffic, hands each listed pair to a contact law
// (an "evaluator" in HOOMD-blue's sense: a small struct with `evaluate` and capability flags,
// the concept ContactLaw of contact_law.hpp)
// and accumulates forces, torques and, on recording steps only, the virial and contact count.
//
// It works in the list's run order (neighbor_list.hpp): along a run the two members of the
// pairs are consecutive particles, so every pass reads and writes them with contiguous vector
// loads and stores, no gathers or scatters. Passes:
//   1. per pair (SIMD): the pair's state, the law, the pair force; a law with history is
//      evaluated in its stages (contact, then tangential), one pass each over a block of pairs;
//   2. per run (SIMD): add the pair forces to the first members, subtract them from the second
//      (and the torques to both); then velocity Verlet's final half kick if asked for;
//   3. on recording steps (SIMD): virial, contact count, the law's elastic energy, largest
//      overlap;
//   4. in the energy mode (steps of the energy balance only, a template flag compiled out of
//      the other steps): the force split of contact_force_split.hpp, from the normal parts
//      pass 1 then also keeps per pair.
// The history, the pair forces and the recording arrays are in run order. A law without
// `needs_rotation` never reads spins or writes torques; one without `needs_history` has no
// history arrays at all. Every order of summation is fixed by the list, so results depend on
// the inputs only.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "contact_constants.hpp"
#include "contact_force_split.hpp"
#include "contact_law.hpp"
#include "isa_namespace.hpp"
#include "neighbor_list.hpp"
#include "pair_buffers.hpp"
#include "particles.hpp"
#include "stage_columns.hpp"
#include "tangential_history.hpp"
#include "velocity_verlet.hpp"

namespace orowan::kernel {

OROWAN_KERNEL_ISA_BEGIN
namespace pair_loop_detail {

// Element `offset` of `v`, or null for an array the caller does not use (left empty).
template <class T>
T* element(std::vector<T>& v, std::size_t offset) {
  return v.empty() ? nullptr : v.data() + offset;
}

// Where pass 1 of the energy mode keeps the normal parts of the pairs from `offset` on.
struct PairEnergyParts {
  double *elastic_x, *elastic_y, *damping_x, *damping_y, *elastic_energy;
  PairEnergyParts(PairScratch& scratch, std::size_t offset)
      : elastic_x(element(scratch.elastic_x, offset)),
        elastic_y(element(scratch.elastic_y, offset)),
        damping_x(element(scratch.damping_x, offset)),
        damping_y(element(scratch.damping_y, offset)),
        elastic_energy(element(scratch.elastic_energy, offset)) {}
  void store(std::size_t k, const PairOutput& out) const {
    elastic_x[k] = out.elastic_force * out.normal_x;
    elastic_y[k] = out.elastic_force * out.normal_y;
    damping_x[k] = out.damping_force * out.normal_x;
    damping_y[k] = out.damping_force * out.normal_y;
    elastic_energy[k] = out.elastic_energy;
  }
};

// Pass 1 (a one-stage law) or its first stage (a staged law, into the columns from row
// `row`) for the pairs offset .. offset + count - 1 of `run`.
template <ContactLaw Law, bool Record, bool Energy>
void evaluate_run(const Law law, const NeighborList::Run& run, std::size_t offset,
                  std::size_t count, std::size_t row, const Particles& particles,
                  PairScratch& scratch) {
  // Member i of pair k is particle i0 + k, member j particle i0 + k + step: with one base
  // pointer per array for both members, the loop needs few registers.
  const std::size_t i0 = static_cast<std::size_t>(run.first) + offset;
  const std::size_t q0 = static_cast<std::size_t>(run.begin) + offset;
  const std::ptrdiff_t step = run.second - run.first;
  const double shift = run.shift_x;
  const double* const x = particles.x.data() + i0;
  const double* const y = particles.y.data() + i0;
  const double* const vx = particles.vx.data() + i0;
  const double* const vy = particles.vy.data() + i0;
  const double* const omega = particles.omega.data() + i0;
  double* const pair_fx = element(scratch.fx, q0);
  double* const pair_fy = element(scratch.fy, q0);
  double* const pair_torque = element(scratch.torque, q0);
  double* const pair_dx = element(scratch.dx, q0);
  double* const pair_dy = element(scratch.dy, q0);
  double* const pair_overlap = element(scratch.overlap, q0);
  const PairEnergyParts energy(scratch, q0);
  const StageColumns<stage_block> columns{scratch.columns.data()};
#pragma omp simd
  for (std::size_t k = 0; k < count; ++k) {
    const std::ptrdiff_t i = static_cast<std::ptrdiff_t>(k), j = i + step;
    PairInput input;
    input.dx = x[i] - x[j] - shift;
    input.dy = y[i] - y[j];
    input.dvx = vx[i] - vx[j];
    input.dvy = vy[i] - vy[j];
    input.spin_sum = Law::needs_rotation ? omega[i] + omega[j] : 0.0;
    if constexpr (Record) {
      pair_dx[k] = input.dx;
      pair_dy[k] = input.dy;
    }
    if constexpr (Law::needs_history) {
      law.template contact<Energy>(input, columns, row + k);
    } else {
      const PairOutput out = law.evaluate(input, /*update_history=*/true);
      pair_fx[k] = out.fx;
      pair_fy[k] = out.fy;
      if constexpr (Law::needs_rotation) pair_torque[k] = out.torque;
      if constexpr (Record || Energy) pair_overlap[k] = out.overlap;
      if constexpr (Energy) energy.store(k, out);
    }
  }
}

// The second stage of a staged law for the pairs q0 .. q0 + count - 1 (run order), from the
// columns.
template <ContactLaw Law, bool Record, bool UpdateHistory, bool Energy>
void evaluate_second_stage(const Law law, std::size_t q0, std::size_t count,
                           TangentialHistory& history, PairScratch& scratch) {
  double* const pair_fx = scratch.fx.data() + q0;
  double* const pair_fy = scratch.fy.data() + q0;
  double* const pair_torque = scratch.torque.data() + q0;
  double* const pair_overlap = element(scratch.overlap, q0);
  double* const history_x = history.x.data() + q0;
  double* const history_y = history.y.data() + q0;
  const PairEnergyParts energy(scratch, q0);
  const StageColumns<stage_block> columns{scratch.columns.data()};
#pragma omp simd
  for (std::size_t k = 0; k < count; ++k) {
    const PairOutput out =
        law.template tangential<UpdateHistory, Energy>(columns, k, history_x[k], history_y[k]);
    pair_fx[k] = out.fx;
    pair_fy[k] = out.fy;
    pair_torque[k] = out.torque;
    if constexpr (Record || Energy) pair_overlap[k] = out.overlap;
    if constexpr (Energy) energy.store(k, out);
  }
}

template <ContactLaw Law, bool Record, bool UpdateHistory, bool Energy>
void evaluate_pairs(const Law& law, const NeighborList& list, const Particles& particles,
                    TangentialHistory& history, PairScratch& scratch) {
  // (The loops below take the law by value: a local copy, which their stores cannot alias, so
  // its constants stay in registers instead of being reloaded in every iteration.)
  if constexpr (!Law::needs_history) {
    for (const NeighborList::Run& run : list.runs) {
      evaluate_run<Law, Record, Energy>(law, run, 0, static_cast<std::size_t>(run.length), 0,
                                        particles, scratch);
    }
  } else {
    // Blocks of stage_block pairs in run order: the first stage run by run over the block, then
    // the second over the whole block, so that the columns between them stay in the L1 cache.
    const std::size_t pair_count = list.size();
    std::size_t r = 0;  // first run that reaches into the block
    for (std::size_t block = 0; block < pair_count; block += stage_block) {
      const std::size_t block_end = std::min(block + stage_block, pair_count);
      for (; r < list.runs.size(); ++r) {
        const NeighborList::Run& run = list.runs[r];
        const std::size_t begin = static_cast<std::size_t>(run.begin);
        const std::size_t end = begin + static_cast<std::size_t>(run.length);
        const std::size_t from = std::max(begin, block), to = std::min(end, block_end);
        evaluate_run<Law, Record, Energy>(law, run, from - begin, to - from, from - block,
                                          particles, scratch);
        if (end > block_end) break;  // the run continues in the next block
      }
      evaluate_second_stage<Law, Record, UpdateHistory, Energy>(law, block, block_end - block,
                                                                history, scratch);
    }
  }
}

// Pass 2: force (and torque) on every particle, F_i = sum over pairs (i, j) of F_ij minus sum
// over pairs (j, i) of F_ji; the torque of a pair acts on both members. Then, with a kick, the
// final half kick of the mobile particles.
template <bool Rotation>
void sum_pair_forces(const NeighborList& list, const PairScratch& scratch, Particles& particles,
                     const HalfKick* kick) {
  std::fill(particles.fx.begin(), particles.fx.end(), 0.0);
  std::fill(particles.fy.begin(), particles.fy.end(), 0.0);
  if constexpr (Rotation) std::fill(particles.torque.begin(), particles.torque.end(), 0.0);
  for (const NeighborList::Run& run : list.runs) {
    const std::size_t length = static_cast<std::size_t>(run.length);
    const double* const pair_fx = scratch.fx.data() + run.begin;
    const double* const pair_fy = scratch.fy.data() + run.begin;
    const double* const pair_torque = Rotation ? scratch.torque.data() + run.begin : nullptr;
    // The two members' ranges may overlap (j = i + 1 along a row): one loop each.
    double* const fxi = particles.fx.data() + run.first;
    double* const fyi = particles.fy.data() + run.first;
    double* const torquei = Rotation ? particles.torque.data() + run.first : nullptr;
#pragma omp simd
    for (std::size_t k = 0; k < length; ++k) {
      fxi[k] += pair_fx[k];
      fyi[k] += pair_fy[k];
      if constexpr (Rotation) torquei[k] += pair_torque[k];
    }
    double* const fxj = particles.fx.data() + run.second;
    double* const fyj = particles.fy.data() + run.second;
    double* const torquej = Rotation ? particles.torque.data() + run.second : nullptr;
#pragma omp simd
    for (std::size_t k = 0; k < length; ++k) {
      fxj[k] -= pair_fx[k];
      fyj[k] -= pair_fy[k];
      if constexpr (Rotation) torquej[k] += pair_torque[k];
    }
  }
  if (kick != nullptr) {
    const double velocity_factor = kick->velocity_factor, spin_factor = kick->spin_factor;
    double* const vx = particles.vx.data();
    double* const vy = particles.vy.data();
    double* const omega = particles.omega.data();
    const double* const fx = particles.fx.data();
    const double* const fy = particles.fy.data();
    const double* const torque = particles.torque.data();
#pragma omp simd
    for (std::size_t i = kick->begin; i < kick->end; ++i) {
      vx[i] += velocity_factor * fx[i];
      vy[i] += velocity_factor * fy[i];
      if constexpr (Rotation) omega[i] += spin_factor * torque[i];
    }
  }
}

// Pass 3: the sums of a recording step, from the pair vectors and forces of pass 1; the elastic
// energy is the law's (taken by value, as in pass 1).
template <ContactLaw Law>
void sum_pair_observables(const Law law, const NeighborList& list, const PairScratch& scratch,
                          PairSums& sums) {
  double virial_xx = 0.0, virial_yy = 0.0, virial_xy = 0.0, virial_yx = 0.0;
  double contacts = 0.0, elastic = 0.0, max_overlap = 0.0;
  for (const NeighborList::Run& run : list.runs) {
    const std::size_t length = static_cast<std::size_t>(run.length);
    const double w = run.virial_weight;
    const double* const pair_fx = scratch.fx.data() + run.begin;
    const double* const pair_fy = scratch.fy.data() + run.begin;
    const double* const pair_dx = scratch.dx.data() + run.begin;
    const double* const pair_dy = scratch.dy.data() + run.begin;
    const double* const pair_overlap = scratch.overlap.data() + run.begin;
#pragma omp simd reduction(+ : virial_xx, virial_yy, virial_xy, virial_yx, contacts, elastic) \
    reduction(max : max_overlap)
    for (std::size_t k = 0; k < length; ++k) {
      const double overlap = pair_overlap[k];
      virial_xx += w * pair_dx[k] * pair_fx[k];
      virial_yy += w * pair_dy[k] * pair_fy[k];
      virial_xy += w * pair_dx[k] * pair_fy[k];
      virial_yx += w * pair_dy[k] * pair_fx[k];
      const double touching = overlap > 0.0 ? 1.0 : 0.0;
      contacts += touching * 2.0 * w;
      elastic += law.elastic_energy(overlap);
      max_overlap = std::max(max_overlap, overlap);
    }
  }
  sums.virial_xx = virial_xx;
  sums.virial_yy = virial_yy;
  sums.virial_xy = virial_xy;
  sums.virial_yx = virial_yx;
  sums.mobile_contacts = contacts;
  sums.elastic_energy = elastic;
  sums.max_overlap = max_overlap;
}

// Pass 4 (energy mode): the split of the forces just summed into particles.fx, fy, torque, from
// the normal parts pass 1 kept per pair and the history the evaluation left (run order). Per
// block of pairs of a run: the energies, then the sums onto the first and the second members.
constexpr std::size_t split_block = 256;

template <ContactLaw Law>
void sum_contact_force_split(const ContactConstants& c, const NeighborList& list,
                             const PairScratch& scratch, const Particles& p,
                             const TangentialHistory& history, ContactForceSplit& split) {
  const std::size_t count = p.size();
  for (auto* part : {&split.hertz_x, &split.hertz_y, &split.damping_x, &split.damping_y}) {
    std::fill(part->begin(), part->end(), 0.0);
  }
  double normal_energy = 0.0, tangential_energy = 0.0;
  for (const NeighborList::Run& run : list.runs) {
    const std::size_t length = static_cast<std::size_t>(run.length);
    const std::ptrdiff_t step = run.second - run.first;
    for (std::size_t offset = 0; offset < length; offset += split_block) {
      const std::size_t pairs = std::min(split_block, length - offset);
      const std::size_t i0 = static_cast<std::size_t>(run.first) + offset;
      const std::size_t q0 = static_cast<std::size_t>(run.begin) + offset;  // run order
      const double* const elastic_energy = scratch.elastic_energy.data() + q0;
      const double* const overlap = scratch.overlap.data() + q0;
      const double* const history_x = Law::needs_history ? history.x.data() + q0 : nullptr;
      const double* const history_y = Law::needs_history ? history.y.data() + q0 : nullptr;
#pragma omp simd reduction(+ : normal_energy, tangential_energy)
      for (std::size_t k = 0; k < pairs; ++k) {
        normal_energy += elastic_energy[k];
        if constexpr (Law::needs_history) {
          // h is 0 off contact.
          tangential_energy +=
              Law::history_energy(c, std::sqrt(overlap[k]), history_x[k], history_y[k]);
        }
      }
      // The two members' ranges may overlap (j = i + 1 along a row): one loop each.
      for (const auto& [first, sign] : {std::pair{i0, 1.0}, std::pair{i0 + step, -1.0}}) {
        const double* const hertz_x = scratch.elastic_x.data() + q0;
        const double* const hertz_y = scratch.elastic_y.data() + q0;
        const double* const damping_x = scratch.damping_x.data() + q0;
        const double* const damping_y = scratch.damping_y.data() + q0;
        double* const sum_hertz_x = split.hertz_x.data() + first;
        double* const sum_hertz_y = split.hertz_y.data() + first;
        double* const sum_damping_x = split.damping_x.data() + first;
        double* const sum_damping_y = split.damping_y.data() + first;
#pragma omp simd
        for (std::size_t k = 0; k < pairs; ++k) {
          sum_hertz_x[k] += sign * hertz_x[k];
          sum_hertz_y[k] += sign * hertz_y[k];
          sum_damping_x[k] += sign * damping_x[k];
          sum_damping_y[k] += sign * damping_y[k];
        }
      }
    }
  }
  split.normal_elastic_energy = normal_energy;
  split.tangential_elastic_energy = tangential_energy;
  if constexpr (!Law::needs_history) return;  // no tangential part (empty arrays)
  for (std::size_t i = 0; i < count; ++i) {
    split.tangential_x[i] = p.fx[i] - split.hertz_x[i] - split.damping_x[i];
    split.tangential_y[i] = p.fy[i] - split.hertz_y[i] - split.damping_y[i];
    split.tangential_torque[i] = p.torque[i];
  }
}

template <ContactLaw Law, bool Record, bool Energy>
void compute_pair_forces(const Law& law, const NeighborList& list, Particles& particles,
                         TangentialHistory& history, bool update_history, PairScratch& scratch,
                         PairSums* sums, const HalfKick* kick, ContactForceSplit* split) {
  if (update_history || !Law::needs_history) {
    evaluate_pairs<Law, Record, true, Energy>(law, list, particles, history, scratch);
  } else {
    evaluate_pairs<Law, Record, false, Energy>(law, list, particles, history, scratch);
  }
  sum_pair_forces<Law::needs_rotation>(list, scratch, particles, kick);
  if constexpr (Record) sum_pair_observables(law, list, scratch, *sums);
  if constexpr (Energy) {
    sum_contact_force_split<Law>(law.constants, list, scratch, particles, history, *split);
  }
}

}  // namespace pair_loop_detail

// Forces (and torques) on all particles from the listed pairs, with the history in the list's
// run order, and the outputs asked for. `update_history` is false only for the first evaluation
// of a run (LAMMPS `setup`), see hertz_mindlin_tsuji.hpp. Each combination of outputs is its own
// instance of the loop, so the normal steps carry no code of the others.
template <ContactLaw Law>
void compute_pair_forces(const Law& law, const NeighborList& list, Particles& particles,
                         TangentialHistory& history, bool update_history, PairScratch& scratch,
                         const PairLoopOutputs& outputs = {}) {
  using pair_loop_detail::compute_pair_forces;
  const auto run = [&]<bool Record, bool Energy>() {
    compute_pair_forces<Law, Record, Energy>(law, list, particles, history, update_history, scratch,
                                             outputs.sums, outputs.kick, outputs.split);
  };
  const bool record = outputs.sums != nullptr, energy = outputs.split != nullptr;
  if (record && energy) {
    run.template operator()<true, true>();
  } else if (record) {
    run.template operator()<true, false>();
  } else if (energy) {
    run.template operator()<false, true>();
  } else {
    run.template operator()<false, false>();
  }
}

// The force split of the energy balance for the forces the particles hold, for a balance
// started between steps: `particles` has the positions and velocities the forces were evaluated
// with, `history` (run order) what that evaluation left. Pass 1 re-evaluates the normal parts
// (on `updated`, a copy of the history the caller makes: nothing given changes), pass 4 splits
// the forces held. Buffers sized by the caller, as above.
template <ContactLaw Law>
void measure_contact_force_split(const Law& law, const NeighborList& list,
                                 const Particles& particles, const TangentialHistory& history,
                                 TangentialHistory& updated, PairScratch& scratch,
                                 ContactForceSplit& split) {
  using namespace pair_loop_detail;
  evaluate_pairs<Law, false, false, true>(law, list, particles, updated, scratch);
  sum_contact_force_split<Law>(law.constants, list, scratch, particles, history, split);
}

OROWAN_KERNEL_ISA_END
}  // namespace orowan::kernel
