#pragma once
// The one generic pair loop: owns the memory traffic, hands each listed pair to a contact law
// (an "evaluator" in HOOMD-blue's sense: a small struct with `evaluate` and capability flags)
// and accumulates forces, torques and, on recording steps only, the virial and contact count.
//
// Two passes, so that the expensive one vectorises:
//   1. per pair (SIMD): gather the pair's state, evaluate the law, store the pair force;
//   2. per pair (scalar): scatter-add +F to i and -F to j, the torque to both.
// A law without `needs_rotation` never reads spins or writes torques; one without
// `needs_history` has no history arrays at all.

#include <algorithm>
#include <cmath>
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
};

template <class Law, bool Record>
void compute_pair_forces(const Law& law, const NeighborList& list, Particles& particles,
                         TangentialHistory& history, bool update_history, PairScratch& scratch,
                         PairSums* sums) {
  const std::size_t pair_count = list.size();
  scratch.fx.resize(pair_count);
  scratch.fy.resize(pair_count);
  if constexpr (Law::needs_rotation) scratch.torque.resize(pair_count);

  const std::int32_t* const first = list.first.data();
  const std::int32_t* const second = list.second.data();
  const double* const shift_x = list.shift_x.data();
  const double* const weight = list.virial_weight.data();
  const double* const x = particles.x.data();
  const double* const y = particles.y.data();
  const double* const vx = particles.vx.data();
  const double* const vy = particles.vy.data();
  const double* const omega = particles.omega.data();
  double* const pair_fx = scratch.fx.data();
  double* const pair_fy = scratch.fy.data();
  double* const pair_torque = scratch.torque.data();
  double* const history_x = history.x.data();
  double* const history_y = history.y.data();
  const double elastic_prefactor = 0.4 * law.constants.normal_stiffness;

  double virial_xx = 0.0, virial_yy = 0.0, virial_xy = 0.0, virial_yx = 0.0;
  double contacts = 0.0, elastic = 0.0, max_overlap = 0.0;

#pragma omp simd reduction(+ : virial_xx, virial_yy, virial_xy, virial_yx, contacts, elastic) \
    reduction(max : max_overlap)
  for (std::size_t p = 0; p < pair_count; ++p) {
    const std::int32_t i = first[p];
    const std::int32_t j = second[p];
    PairKinematics kinematics;
    kinematics.dx = x[i] - x[j] - shift_x[p];
    kinematics.dy = y[i] - y[j];
    kinematics.dvx = vx[i] - vx[j];
    kinematics.dvy = vy[i] - vy[j];
    kinematics.spin_sum = Law::needs_rotation ? omega[i] + omega[j] : 0.0;
    PairForce force;
    if constexpr (Law::needs_history) {
      force = law.evaluate(kinematics, history_x[p], history_y[p], update_history);
    } else {
      force = law.evaluate(kinematics);
    }
    pair_fx[p] = force.fx;
    pair_fy[p] = force.fy;
    if constexpr (Law::needs_rotation) pair_torque[p] = force.torque;
    if constexpr (Record) {
      const double w = weight[p];
      virial_xx += w * kinematics.dx * force.fx;
      virial_yy += w * kinematics.dy * force.fy;
      virial_xy += w * kinematics.dx * force.fy;
      virial_yx += w * kinematics.dy * force.fx;
      const double touching = force.overlap > 0.0 ? 1.0 : 0.0;
      contacts += touching * 2.0 * w;
      elastic += elastic_prefactor * force.overlap * force.overlap * std::sqrt(force.overlap);
      max_overlap = std::max(max_overlap, force.overlap);
    }
  }

  double* const fx = particles.fx.data();
  double* const fy = particles.fy.data();
  double* const torque = particles.torque.data();
  std::fill(particles.fx.begin(), particles.fx.end(), 0.0);
  std::fill(particles.fy.begin(), particles.fy.end(), 0.0);
  if constexpr (Law::needs_rotation) std::fill(particles.torque.begin(), particles.torque.end(), 0.0);
  for (std::size_t p = 0; p < pair_count; ++p) {
    const std::int32_t i = first[p];
    const std::int32_t j = second[p];
    fx[i] += pair_fx[p];
    fy[i] += pair_fy[p];
    fx[j] -= pair_fx[p];
    fy[j] -= pair_fy[p];
    if constexpr (Law::needs_rotation) {
      torque[i] += pair_torque[p];
      torque[j] += pair_torque[p];
    }
  }

  if constexpr (Record) {
    sums->virial_xx = virial_xx;
    sums->virial_yy = virial_yy;
    sums->virial_xy = virial_xy;
    sums->virial_yx = virial_yx;
    sums->mobile_contacts = contacts;
    sums->elastic_energy = elastic;
    sums->max_overlap = max_overlap;
  }
}

}  // namespace orowan::kernel
