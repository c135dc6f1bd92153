#pragma once
// The interface every contact law has: what the pair loop (pair_loop.hpp) hands to a law for one
// pair and what the law returns, so that one loop and one set of tests serve every law. The
// concept `ContactLaw` below states it; the pair loop's templates require it.
//
// A law is a small struct (an "evaluator" in HOOMD-blue's sense) with
//   static constexpr bool needs_history;   // keeps a tangential displacement per pair
//   static constexpr bool needs_rotation;  // reads spins, exerts torques
//   ContactConstants constants;            // contact_constants.hpp
//   PairOutput evaluate(const PairInput&, bool update_history) const;
//   double elastic_energy(double overlap) const;  // potential of its normal elastic force [J]
// A law without `needs_rotation` is handed spin_sum = 0 and returns torque = 0; one without
// `needs_history` ignores the history slot and returns h = 0. `update_history` is false only for
// the first evaluation of a run (LAMMPS `setup`, see hertz_mindlin_tsuji.hpp). A law whose
// evaluation is split into stages for speed (hertz_mindlin_tsuji.hpp) runs them in the loop;
// `evaluate` runs the same stages on one pair, with the same rounding. A law with history is
// staged (`StagedContactLaw`): the pair loop runs its stages and sums its spring energy.

#include <concepts>
#include <cstddef>
#include <type_traits>

#include "contact_constants.hpp"
#include "isa_namespace.hpp"
#include "stage_columns.hpp"

namespace orowan::kernel {

// The relative state of sphere i with respect to sphere j, and the pair's history slot.
struct PairInput {
  double dx = 0.0, dy = 0.0;    // r_i - r_j (periodic image applied) [m]
  double dvx = 0.0, dvy = 0.0;  // v_i - v_j [m/s]
  double spin_sum = 0.0;        // omega_i + omega_j [rad/s] (laws that need rotation)
  double history_x = 0.0;       // h, tangential displacement of i relative to j [m], before
  double history_y = 0.0;       //   the evaluation (laws that need history)
};

// What a law returns for one pair. The force on j is the negative of the force on i; the torque
// acts with the same sign on both spheres (lever arm d/2 - xi/2 each).
struct PairOutput {
  double fx = 0.0, fy = 0.0;  // force on i from j [N]
  double torque = 0.0;        // about z, on each of i and j [N m]
  double overlap = 0.0;       // xi = d - r [m], 0 when not touching
  double history_x = 0.0;     // h after the evaluation [m] (0 off contact and without history)
  double history_y = 0.0;
  // The normal part of the force for the energy balance (energy_balance.hpp): it is
  // (elastic_force + damping_force) n, and the rest of (fx, fy) is tangential.
  double normal_x = 0.0, normal_y = 0.0;  // n = (r_i - r_j)/r
  double elastic_force = 0.0;             // Hertz k_n xi^{3/2} [N]
  double damping_force = 0.0;             // Tsuji -eta (v_i - v_j).n [N]
  double elastic_energy = 0.0;            // its potential U_n = (2/5) k_n xi^{5/2} [J]
};

OROWAN_KERNEL_ISA_BEGIN

// What the pair loop asks of a law with history: the two stages (contact, then tangential)
// over the columns of a block of pairs, the column count, and the energy of its spring.
template <class Law>
concept StagedContactLaw = requires(const Law law, const PairInput input,
                                    const StageColumns<1> columns, std::size_t row, double h) {
  { Law::column_count } -> std::convertible_to<std::size_t>;
  law.template contact<false>(input, columns, row);
  law.template contact<true>(input, columns, row);
  { law.template tangential<true, false>(columns, row, h, h) } -> std::same_as<PairOutput>;
  { law.template tangential<false, true>(columns, row, h, h) } -> std::same_as<PairOutput>;
  { Law::history_energy(law.constants, h, h, h) } -> std::same_as<double>;
};

template <class Law>
concept ContactLaw = requires(const Law law, const PairInput input, double overlap) {
  typename std::bool_constant<Law::needs_history>;  // compile-time flags
  typename std::bool_constant<Law::needs_rotation>;
  { law.constants } -> std::convertible_to<const ContactConstants&>;
  { law.evaluate(input, true) } -> std::same_as<PairOutput>;
  { law.elastic_energy(overlap) } -> std::same_as<double>;
  requires !Law::needs_history || StagedContactLaw<Law>;
};

OROWAN_KERNEL_ISA_END

}  // namespace orowan::kernel
