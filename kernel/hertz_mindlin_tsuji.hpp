#pragma once
// Hertz-Mindlin contact with Tsuji damping and a Coulomb cap: LAMMPS
//   pair_style granular, hertz/material E e nu damping tsuji tangential mindlin NULL 1.0 mu_p
// in the plane (positions and velocities in xy, spins about z), sub-models in LAMMPS' order:
// geometry -> normal (hertz_tsuji.hpp) -> damping -> friction limit -> tangential -> torques.
//
// Tangential (per contact history h = accumulated tangential displacement [m]):
//   1. frame update (Luding, Granular Matter 10 (2008) 235, eq. 17): if
//      |h.n| k_t sqrt(xi) > 1e-10 mu_p |F_n|, project h onto the tangent plane and rescale it
//      to its old magnitude;
//   2. h += v_t dt,  v_t = v_ij - (v_ij.n) n - (d/2)(omega_i + omega_j) z x n;
//   3. trial force F*_t = -k_t sqrt(xi) h - eta v_t (the same eta as the normal damping);
//   4. Coulomb cap: if |F*_t| > mu_p |F_n| (|F_n| of the damped total force),
//      F_t = mu_p |F_n| F*_t/|F*_t| and h = -(F_t + eta v_t)/(k_t sqrt(xi)); if h = 0 (a contact
//      whose trial force is pure damping) F_t = 0 instead, as LAMMPS does;
//   5. torque on both spheres -(d/2 - xi/2) (n x F_t).z.
// Steps 1-2 are skipped in the first force evaluation of a run (LAMMPS `setup`), step 4's reset
// is not. Off contact h = 0.
//
// In the plane, with the unit tangent t = z x n = (-n_y, n_x), all of this is scalar along t:
//   v_t = w t with w = (v_i - v_j).t - (d/2)(omega_i + omega_j);
//   step 1's projection of h onto the tangent line is (h.t) t, of magnitude |h.t|, so "project
//   and rescale to |h|" is h <- sign(h.t) |h| t (0 if h.t = 0, LAMMPS' zero projected
//   magnitude); the history is then along t, and stays so through steps 2 and 4;
//   the trial force is F*_t = f_t t + f_n n with f_t = -k_t sqrt(xi) (h.t) - eta w and
//   f_n = -k_t sqrt(xi) (h.n); the torque is -(d/2 - xi/2) f_t (n x t = 1).
// The law works with the components (h.t, h.n) and stores h as a vector again; this is the
// LAMMPS vector algebra to rounding. After step 1 either h.n = 0 (rotated) or
// |f_n| = |h.n| k_t sqrt(xi) <= 1e-10 mu_p |F_n| (not rotated), so |F*_t| = |f_t| to rounding
// wherever the cap matters (f_n^2 is below 1e-20 of the cap's square); the first evaluation,
// without step 1, takes the full magnitude.
//
// Written branch-free (selects instead of ifs, `&` instead of `&&`; the caps of contacts that do
// not slide are computed and discarded) so that the pair loop vectorises it, and in two stages
// that the pair loop runs as two passes over each block of pairs, the first leaving what the
// second needs in columns (one array per quantity, indexed by pair, stage_columns.hpp):
//   1. `contact`:    geometry, normal force and damping, tangential slip speed w;
//   2. `tangential`: steps 1-5, the pair force and torque.
// Why stages: each is a chain of at most three dependent square roots or divisions. As one loop
// body the chain was ~150 cycles long, too long for the processor to overlap iterations, and
// the loop ran 3x slower than its instruction count allows. `evaluate` runs both stages on one
// pair (the same code and the same rounding). With `Energy` (steps of the energy balance) the
// stages also pass on and return the normal force's parts (contact_law.hpp); off, they compile
// to the code without them.

#include <cmath>
#include <cstddef>

#include "hertz_tsuji.hpp"
#include "isa_namespace.hpp"
#include "stage_columns.hpp"

namespace orowan::kernel {
OROWAN_KERNEL_ISA_BEGIN

struct HertzMindlinTsuji {
  static constexpr bool needs_history = true;
  static constexpr bool needs_rotation = true;
  // Correctly rounded square roots and divisions per pair (bench/divider_floor.hpp): those of
  // the normal contact (hertz_tsuji.hpp, 3 and 1), |h| of the frame update and the one
  // division of the Coulomb cap.
  static constexpr int square_roots_per_pair = 4;
  static constexpr int divisions_per_pair = 2;
  ContactConstants constants;

  // Columns passed from stage 1 to stage 2.
  enum Column : std::size_t {
    touching,  // 1 in contact, 0 not
    normal_x,  // n, unit normal from j to i
    normal_y,
    overlap,           // xi [m]
    sqrt_overlap,      // sqrt(xi)
    damping,           // eta [kg/s]
    normal_force,      // F_n [N]
    tangential_speed,  // w = v_t.t [m/s]
    elastic_force,     // k_n xi^{3/2} [N] (Energy only)
    damping_force,     // -eta (v_i - v_j).n [N] (Energy only)
    column_count
  };

  // The energy of the Mindlin spring of a pair, 1/2 k_t sqrt(xi) |h|^2 [J] (energy_balance.hpp:
  // not a potential of the spring force, since the stiffness changes with xi).
  static double history_energy(const ContactConstants& c, double sqrt_overlap, double history_x,
                               double history_y) {
    return 0.5 * c.tangential_stiffness * sqrt_overlap *
           (history_x * history_x + history_y * history_y);
  }

  // Stage 1.
  template <bool Energy = false, class Columns>
  void contact(const PairInput& k, Columns column, std::size_t p) const {
    const ContactConstants& c = constants;
    const NormalContact n = hertz_tsuji_normal(c, k);
    // Slip at the contact point (LAMMPS uses the full radii here).
    const double spin = 0.5 * c.diameter * k.spin_sum;
    column(touching, p) = n.touching ? 1.0 : 0.0;
    column(normal_x, p) = n.nx;
    column(normal_y, p) = n.ny;
    column(overlap, p) = n.overlap;
    column(sqrt_overlap, p) = n.sqrt_overlap;
    column(damping, p) = n.damping;
    column(normal_force, p) = n.force;
    column(tangential_speed, p) = n.nx * k.dvy - n.ny * k.dvx - spin;
    if constexpr (Energy) {
      column(elastic_force, p) = n.elastic_force;
      column(damping_force, p) = -n.damping * n.normal_velocity;
    }
  }

  // Stage 2: steps 1-2 (unless UpdateHistory is false: first evaluation of a run), 3, 4, 5.
  template <bool UpdateHistory, bool Energy = false, class Columns>
  PairOutput tangential(Columns column, std::size_t p, double& history_x, double& history_y) const {
    const ContactConstants& c = constants;
    const double nx = column(normal_x, p), ny = column(normal_y, p);
    const double w = column(tangential_speed, p);
    const double eta = column(damping, p);
    const double force = column(normal_force, p);
    const double spring = c.tangential_stiffness * column(sqrt_overlap, p);  // k_t sqrt(xi)
    const double critical_force = c.friction * std::fabs(force);

    // h in the contact frame: along t and along n.
    const double hx = history_x, hy = history_y;
    double along_t = nx * hy - ny * hx;
    double along_n = nx * hx + ny * hy;
    if constexpr (UpdateHistory) {
      // 1. frame update: h <- sign(h.t) |h| t.
      const bool rotate_frame = std::fabs(along_n) * spring > 1e-10 * critical_force;
      const double magnitude = std::sqrt(hx * hx + hy * hy);
      const double rotated = along_t != 0.0 ? std::copysign(magnitude, along_t) : 0.0;
      along_t = rotate_frame ? rotated : along_t;
      along_n = rotate_frame ? 0.0 : along_n;
      // 2. increment by v_t dt.
      along_t += w * c.time_step;
    }

    // 3. trial force.
    double force_t = -spring * along_t - eta * w;
    double force_n = -spring * along_n;
    const double trial_magnitude =
        UpdateHistory ? std::fabs(force_t) : std::sqrt(force_t * force_t + force_n * force_n);

    // 4. Coulomb cap with history reset (F_t = 0 if there is no history).
    const bool sliding = trial_magnitude > critical_force;
    const bool has_history = std::fabs(along_t) + std::fabs(along_n) != 0.0;  // h != 0
    // The cap's scale mu_p |F_n| / |F*_t| and the history reset's 1 / (k_t sqrt(xi)) from one
    // division: the pair loop is bound by its divisions and square roots. Off contact and
    // without a trial force the product is 0 and both are inf or NaN, and neither is used: such
    // a contact does not slide.
    const double inverse_product = 1.0 / (trial_magnitude * spring);
    const double scale = critical_force * (spring * inverse_product);
    const double inverse_spring = trial_magnitude * inverse_product;
    const double slip_t = -(scale * force_t + eta * w) * inverse_spring;
    const double slip_n = scale * along_n;
    along_t = sliding & has_history ? slip_t : along_t;
    along_n = sliding & has_history ? slip_n : along_n;
    const double force_scale = sliding ? (has_history ? scale : 0.0) : 1.0;
    force_t *= force_scale;
    force_n *= force_scale;

    // Off contact the history is zeroed (the forces are zero already: xi = 0 zeroes k_t sqrt(xi),
    // eta and F_n, hence F*_t and the cap).
    const bool in_contact = column(touching, p) != 0.0;
    along_t = in_contact ? along_t : 0.0;
    along_n = in_contact ? along_n : 0.0;
    double new_x = nx * along_n - ny * along_t;
    double new_y = ny * along_n + nx * along_t;
    if constexpr (!UpdateHistory) {
      // Without steps 1-2 the history changes only by the cap's reset (or off contact): keep
      // the given vector exactly otherwise.
      const bool changed = (sliding & has_history) | !in_contact;
      new_x = changed ? new_x : hx;
      new_y = changed ? new_y : hy;
    }
    history_x = new_x;
    history_y = new_y;

    // 5. torque on both spheres, lever arm d/2 - xi/2 (LAMMPS).
    const double xi = column(overlap, p);
    const double lever_arm = 0.5 * c.diameter - 0.5 * xi;
    const double normal_total = force + force_n;
    PairOutput out;
    out.fx = nx * normal_total - ny * force_t;
    out.fy = ny * normal_total + nx * force_t;
    out.torque = -lever_arm * force_t;
    out.overlap = xi;
    if constexpr (Energy) {
      out.normal_x = nx;
      out.normal_y = ny;
      out.elastic_force = column(elastic_force, p);
      out.damping_force = column(damping_force, p);
      out.elastic_energy = hertz_elastic_energy(c.normal_stiffness, xi);
    }
    return out;
  }

  // The potential of the normal elastic force at overlap xi (0 off contact) [J].
  double elastic_energy(double overlap) const {
    return hertz_elastic_energy(constants.normal_stiffness, overlap);
  }

  // The whole law for one pair: both stages in a row.
  PairOutput evaluate(const PairInput& k, bool update_history) const;
};

// Both stages of a staged law (this one or one derived from it) on one pair, through one row of
// columns: the same code and the same rounding as the pair loop's two passes.
template <class StagedLaw>
PairOutput evaluate_both_stages(const StagedLaw& law, const PairInput& k, bool update_history) {
  double values[StagedLaw::column_count];
  const StageColumns<1> column{values};
  law.template contact<true>(k, column, 0);
  double hx = k.history_x, hy = k.history_y;
  PairOutput out = update_history ? law.template tangential<true, true>(column, 0, hx, hy)
                                  : law.template tangential<false, true>(column, 0, hx, hy);
  out.history_x = hx;
  out.history_y = hy;
  return out;
}

inline PairOutput HertzMindlinTsuji::evaluate(const PairInput& k, bool update_history) const {
  return evaluate_both_stages(*this, k, update_history);
}

static_assert(ContactLaw<HertzMindlinTsuji>);

OROWAN_KERNEL_ISA_END
}  // namespace orowan::kernel
