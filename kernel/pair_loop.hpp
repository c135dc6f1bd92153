#pragma once
// The one generic pair loop: owns the memory traffic, hands each listed pair to a contact law
// (an "evaluator" in HOOMD-blue's sense: a small struct with `evaluate` and capability flags)
// and accumulates forces, torques and, on recording steps only, the virial and contact count.
//
// Passes, so that the expensive one vectorises:
//   1. per pair (SIMD): gather the pair's state, evaluate the law, store the pair force; a law
//      with history is evaluated in its stages (contact, then tangential), one pass each;
//   2. per particle (scalar): sum the forces of the pairs it belongs to, read through the
//      list's two indexes (its own group, where it is i, then the pairs where it is j). This
//      gather writes every particle once: no zeroing pass, no read-modify-write chains. The
//      terms are added in pair order, as a scatter over pairs would add them.
//   3. on recording steps (SIMD): virial, contact count, elastic energy, largest overlap.
// A law without `needs_rotation` never reads spins or writes torques; one without
// `needs_history` has no history arrays at all.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "contact_constants.hpp"
#include "neighbor_list.hpp"
#include "particles.hpp"
#include "tangential_history.hpp"

namespace orowan::kernel {

// Sums over pairs made on recording steps (see observables.hpp for what they become).
struct PairSums {
  double virial_xx = 0.0, virial_yy = 0.0, virial_xy = 0.0, virial_yx = 0.0;  // sum w r_a F_b [J]
  double mobile_contacts = 0.0;  // sum over touching pairs of their mobile members
  double elastic_energy = 0.0;   // sum (2/5) k_n xi^{5/2} over touching pairs [J]
  double max_overlap = 0.0;      // [m]
};

// Per-pair results of pass 1, reused from step to step.
struct PairScratch {
  std::vector<double> fx, fy, torque;
  std::vector<double> dx, dy, overlap;  // recording steps only
  std::vector<double> columns;           // staged laws: what a stage passes to the next
};

namespace pair_loop_detail {

// Pairs per block of a staged law: its columns (8 x 256 doubles, 16 KiB) stay in L1.
constexpr std::size_t stage_block = 256;

// Number of columns a staged law passes between its stages (1 for a one-stage law: unused).
template <class Law>
constexpr std::size_t stage_columns() {
  if constexpr (Law::needs_history) {
    return Law::column_count;
  } else {
    return 1;
  }
}

template <class Law, bool Record, bool UpdateHistory>
void evaluate_pairs(const Law& law, const NeighborList& list, const Particles& particles,
                    TangentialHistory& history, PairScratch& scratch) {
  const std::size_t pair_count = list.size();
  const std::int64_t* const first = list.first.data();
  const std::int64_t* const second = list.second.data();
  const double* const shift_x = list.shift_x.data();
  const double* const x = particles.x.data();
  const double* const y = particles.y.data();
  const double* const vx = particles.vx.data();
  const double* const vy = particles.vy.data();
  const double* const omega = particles.omega.data();
  double* const pair_fx = scratch.fx.data();
  double* const pair_fy = scratch.fy.data();
  double* const pair_torque = scratch.torque.data();
  double* const pair_dx = scratch.dx.data();
  double* const pair_dy = scratch.dy.data();
  double* const pair_overlap = scratch.overlap.data();
  double* const history_x = history.x.data();
  double* const history_y = history.y.data();
  double* columns[stage_columns<Law>()] = {};
  if constexpr (Law::needs_history) {
    for (std::size_t f = 0; f < Law::column_count; ++f) {
      columns[f] = scratch.columns.data() + f * stage_block;
    }
  }

  // A one-stage law runs over all pairs at once; a staged law block by block, each stage over
  // the block before the next, so that the columns between stages stay in the L1 cache.
  const std::size_t block = Law::needs_history ? stage_block : std::max<std::size_t>(pair_count, 1);
  for (std::size_t begin = 0; begin < pair_count; begin += block) {
    const std::size_t end = std::min(begin + block, pair_count);
    // Pass 1 proper for a one-stage law; the first stage of a staged law (with history), whose
    // results go to the columns (row p - begin).
#pragma omp simd
    for (std::size_t p = begin; p < end; ++p) {
      const std::int64_t i = first[p];
      const std::int64_t j = second[p];
      PairKinematics kinematics;
      kinematics.dx = x[i] - x[j] - shift_x[p];
      kinematics.dy = y[i] - y[j];
      kinematics.dvx = vx[i] - vx[j];
      kinematics.dvy = vy[i] - vy[j];
      kinematics.spin_sum = Law::needs_rotation ? omega[i] + omega[j] : 0.0;
      if constexpr (Record) {
        pair_dx[p] = kinematics.dx;
        pair_dy[p] = kinematics.dy;
      }
      if constexpr (Law::needs_history) {
        law.contact(kinematics, columns, p - begin);
      } else {
        const PairForce force = law.evaluate(kinematics);
        pair_fx[p] = force.fx;
        pair_fy[p] = force.fy;
        if constexpr (Law::needs_rotation) pair_torque[p] = force.torque;
        if constexpr (Record) pair_overlap[p] = force.overlap;
      }
    }
    if constexpr (Law::needs_history) {
      // Stage 2, from the columns: no gathers.
#pragma omp simd
      for (std::size_t p = begin; p < end; ++p) {
        const PairForce force =
            law.template tangential<UpdateHistory>(columns, p - begin, history_x[p], history_y[p]);
        pair_fx[p] = force.fx;
        pair_fy[p] = force.fy;
        pair_torque[p] = force.torque;
        if constexpr (Record) pair_overlap[p] = force.overlap;
      }
    }
  }
}

// Pass 2: force (and torque) on every particle from the pair forces, F_i = sum over pairs (i, j)
// of F_ij minus sum over pairs (j, i) of F_ji; the torque of a pair acts on both members.
template <bool Rotation>
void sum_pair_forces(const NeighborList& list, const PairScratch& scratch, Particles& particles) {
  const std::size_t count = particles.size();
  const std::int32_t* const group_begin = list.group_begin.data();
  const std::int32_t* const back_begin = list.back_begin.data();
  const std::int32_t* const back_pairs = list.back_pairs.data();
  const double* const pair_fx = scratch.fx.data();
  const double* const pair_fy = scratch.fy.data();
  const double* const pair_torque = scratch.torque.data();
  double* const fx = particles.fx.data();
  double* const fy = particles.fy.data();
  double* const torque = particles.torque.data();
  for (std::size_t i = 0; i < count; ++i) {
    double sum_x = 0.0, sum_y = 0.0, sum_torque = 0.0;
    // Pairs (j, i) have j < i, so they come before i's own group in pair order. (Few pairs per
    // particle: unrolling these loops only adds branches.)
#pragma GCC unroll 1
    for (std::int32_t b = back_begin[i]; b < back_begin[i + 1]; ++b) {
      const std::int32_t p = back_pairs[b];
      sum_x -= pair_fx[p];
      sum_y -= pair_fy[p];
      if constexpr (Rotation) sum_torque += pair_torque[p];
    }
#pragma GCC unroll 1
    for (std::int32_t p = group_begin[i]; p < group_begin[i + 1]; ++p) {
      sum_x += pair_fx[p];
      sum_y += pair_fy[p];
      if constexpr (Rotation) sum_torque += pair_torque[p];
    }
    fx[i] = sum_x;
    fy[i] = sum_y;
    if constexpr (Rotation) torque[i] = sum_torque;
  }
}

// Pass 3: the sums of a recording step, from the pair vectors and forces of pass 1.
inline void sum_pair_observables(const NeighborList& list, const PairScratch& scratch,
                                 double normal_stiffness, PairSums& sums) {
  const std::size_t pair_count = list.size();
  const double* const weight = list.virial_weight.data();
  const double* const pair_fx = scratch.fx.data();
  const double* const pair_fy = scratch.fy.data();
  const double* const pair_dx = scratch.dx.data();
  const double* const pair_dy = scratch.dy.data();
  const double* const pair_overlap = scratch.overlap.data();
  const double elastic_prefactor = 0.4 * normal_stiffness;
  double virial_xx = 0.0, virial_yy = 0.0, virial_xy = 0.0, virial_yx = 0.0;
  double contacts = 0.0, elastic = 0.0, max_overlap = 0.0;
#pragma omp simd reduction(+ : virial_xx, virial_yy, virial_xy, virial_yx, contacts, elastic) \
    reduction(max : max_overlap)
  for (std::size_t p = 0; p < pair_count; ++p) {
    const double w = weight[p];
    const double overlap = pair_overlap[p];
    virial_xx += w * pair_dx[p] * pair_fx[p];
    virial_yy += w * pair_dy[p] * pair_fy[p];
    virial_xy += w * pair_dx[p] * pair_fy[p];
    virial_yx += w * pair_dy[p] * pair_fx[p];
    const double touching = overlap > 0.0 ? 1.0 : 0.0;
    contacts += touching * 2.0 * w;
    elastic += elastic_prefactor * overlap * overlap * std::sqrt(overlap);
    max_overlap = std::max(max_overlap, overlap);
  }
  sums.virial_xx = virial_xx;
  sums.virial_yy = virial_yy;
  sums.virial_xy = virial_xy;
  sums.virial_yx = virial_yx;
  sums.mobile_contacts = contacts;
  sums.elastic_energy = elastic;
  sums.max_overlap = max_overlap;
}

}  // namespace pair_loop_detail

// Forces (and torques) on all particles from the listed pairs; `sums` (recording steps) gets
// the virial and contact sums. `update_history` is false only for the first evaluation of a
// run (LAMMPS `setup`), see hertz_mindlin_tsuji.hpp.
template <class Law, bool Record>
void compute_pair_forces(const Law& law, const NeighborList& list, Particles& particles,
                         TangentialHistory& history, bool update_history, PairScratch& scratch,
                         PairSums* sums) {
  const std::size_t pair_count = list.size();
  scratch.fx.resize(pair_count);
  scratch.fy.resize(pair_count);
  if constexpr (Law::needs_rotation) scratch.torque.resize(pair_count);
  if constexpr (Law::needs_history) scratch.columns.resize(Law::column_count * pair_loop_detail::stage_block);
  if constexpr (Record) {
    scratch.dx.resize(pair_count);
    scratch.dy.resize(pair_count);
    scratch.overlap.resize(pair_count);
  }

  using namespace pair_loop_detail;
  if (update_history || !Law::needs_history) {
    evaluate_pairs<Law, Record, true>(law, list, particles, history, scratch);
  } else {
    evaluate_pairs<Law, Record, false>(law, list, particles, history, scratch);
  }
  sum_pair_forces<Law::needs_rotation>(list, scratch, particles);
  if constexpr (Record) sum_pair_observables(list, scratch, law.constants.normal_stiffness, *sums);
}

}  // namespace orowan::kernel
