#include "energy_balance.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "hertz_tsuji.hpp"

namespace orowan::kernel {
namespace {

// Pairs per block of the split: its per-pair buffers (4 x 256 doubles, 8 KiB) stay in L1.
constexpr std::size_t split_block = 256;

// Splits the contact forces of the listed pairs (see ContactForceSplit) from the positions and
// the velocities of `p`, which must be those the forces were evaluated with; the tangential part
// is what the total force p.fx, p.fy and torque p.torque hold beyond the normal parts. Works
// run by run like the pair loop (pair_loop.hpp): per block of pairs, the pair forces (SIMD),
// then their sums onto the first and the second members (one loop each, SIMD). `Tangential`
// (frictional law: run_history is not null) is a template flag so that the frictionless loop
// has no masked loads from the absent history (masked-off loads from a null address cost a
// microcode assist each: 10x slower).
template <bool Tangential>
void split_contact_forces(const ContactConstants& c, const NeighborList& list, const Particles& p,
                          const TangentialHistory* run_history, ContactForceSplit& split) {
  const std::size_t count = p.size();
  for (auto* part : {&split.hertz_x, &split.hertz_y, &split.damping_x, &split.damping_y}) {
    part->assign(count, 0.0);
  }
  double hertz_x[split_block], hertz_y[split_block], damping_x[split_block], damping_y[split_block];
  double normal_energy = 0.0, tangential_energy = 0.0;
  for (const NeighborList::Run& run : list.runs) {
    const std::size_t length = static_cast<std::size_t>(run.length);
    const std::ptrdiff_t step = run.second - run.first;
    for (std::size_t offset = 0; offset < length; offset += split_block) {
      const std::size_t pairs = std::min(split_block, length - offset);
      const std::size_t i0 = static_cast<std::size_t>(run.first) + offset;
      const std::size_t q0 = static_cast<std::size_t>(run.begin) + offset;  // run order
      const double* const x = p.x.data() + i0;
      const double* const y = p.y.data() + i0;
      const double* const vx = p.vx.data() + i0;
      const double* const vy = p.vy.data() + i0;
      const double* const history_x = Tangential ? run_history->x.data() + q0 : nullptr;
      const double* const history_y = Tangential ? run_history->y.data() + q0 : nullptr;
      const double shift = run.shift_x;
#pragma omp simd reduction(+ : normal_energy, tangential_energy)
      for (std::size_t k = 0; k < pairs; ++k) {
        const std::ptrdiff_t i = static_cast<std::ptrdiff_t>(k), j = i + step;
        const PairKinematics kinematics{x[i] - x[j] - shift, y[i] - y[j], vx[i] - vx[j],
                                        vy[i] - vy[j], 0.0};
        const NormalContact n = hertz_tsuji_normal(c, kinematics);
        const double hertz = hertz_elastic_force(c.normal_stiffness, n.overlap, n.sqrt_overlap);
        // Tsuji damping force along n, -eta (v_i - v_j).n: the integrand of D_n.
        const double damping = -n.damping * (kinematics.dvx * n.nx + kinematics.dvy * n.ny);
        hertz_x[k] = hertz * n.nx;
        hertz_y[k] = hertz * n.ny;
        damping_x[k] = damping * n.nx;
        damping_y[k] = damping * n.ny;
        normal_energy += hertz_elastic_energy(c.normal_stiffness, n.overlap);
        if constexpr (Tangential) {
          const double hx = history_x[k], hy = history_y[k];  // 0 off contact
          tangential_energy += 0.5 * c.tangential_stiffness * n.sqrt_overlap * (hx * hx + hy * hy);
        }
      }
      // The two members' ranges may overlap (j = i + 1 along a row): one loop each.
      for (const auto& [first, sign] : {std::pair{i0, 1.0}, std::pair{i0 + step, -1.0}}) {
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
  if constexpr (!Tangential) {
    split.tangential_x.clear();
    split.tangential_y.clear();
    split.tangential_torque.clear();
    return;
  }
  split.tangential_x.resize(count);
  split.tangential_y.resize(count);
  split.tangential_torque.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    split.tangential_x[i] = p.fx[i] - split.hertz_x[i] - split.damping_x[i];
    split.tangential_y[i] = p.fy[i] - split.hertz_y[i] - split.damping_y[i];
    split.tangential_torque[i] = p.torque[i];
  }
}

void split_contact_forces(const ContactConstants& c, const NeighborList& list, const Particles& p,
                          const TangentialHistory* run_history, ContactForceSplit& split) {
  if (run_history != nullptr) {
    split_contact_forces<true>(c, list, p, run_history, split);
  } else {
    split_contact_forces<false>(c, list, p, run_history, split);
  }
}

}  // namespace

double mobile_kinetic_energy(const Particles& p, double mass, double inertia) {
  double v2 = 0.0, spin2 = 0.0;
  for (std::size_t i = p.mobile_begin; i < p.mobile_end; ++i) {
    v2 += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    spin2 += p.omega[i] * p.omega[i];
  }
  return 0.5 * mass * v2 + 0.5 * inertia * spin2;
}

void EnergyBalanceMeter::start(const ContactConstants& constants, const NeighborList& list,
                               const Particles& evaluated, const TangentialHistory* run_history,
                               double kinetic_energy) {
  *this = EnergyBalanceMeter{};
  constants_ = constants;
  split_contact_forces(constants_, list, evaluated, run_history, split_);
  start_kinetic_ = kinetic_energy;
  start_normal_elastic_ = split_.normal_elastic_energy;
  start_tangential_elastic_ = split_.tangential_elastic_energy;
}

void EnergyBalanceMeter::add_work_before_forces(const Particles& particles) {
  add(half_step_work(particles));
}

void EnergyBalanceMeter::add_work_after_forces(const NeighborList& list, const Particles& particles,
                                               const TangentialHistory* run_history) {
  split_contact_forces(constants_, list, particles, run_history, split_);
  add(half_step_work(particles));
  ++steps_;
}

// dt/2 sum_i F_i . v_i (+ T_i omega_i) over all particles for each part of the split forces, and
// -dt/2 sum over the wall particles of F_i . v_i for the wall drive (wall spins are zero).
EnergyBalanceMeter::StepWork EnergyBalanceMeter::half_step_work(const Particles& p) const {
  const ContactForceSplit& s = split_;
  const std::size_t count = p.size();
  double hertz = 0.0, damping = 0.0, tangential = 0.0, wall = 0.0;
#pragma omp simd reduction(+ : hertz, damping)
  for (std::size_t i = 0; i < count; ++i) {
    hertz += s.hertz_x[i] * p.vx[i] + s.hertz_y[i] * p.vy[i];
    damping += s.damping_x[i] * p.vx[i] + s.damping_y[i] * p.vy[i];
  }
  if (!s.tangential_x.empty()) {
#pragma omp simd reduction(+ : tangential)
    for (std::size_t i = 0; i < count; ++i) {
      tangential += s.tangential_x[i] * p.vx[i] + s.tangential_y[i] * p.vy[i] +
                    s.tangential_torque[i] * p.omega[i];
    }
  }
  // The walls: [0, mobile_begin) and [mobile_end, size).
  for (const auto& [begin, end] :
       {std::pair{std::size_t{0}, p.mobile_begin}, std::pair{p.mobile_end, count}}) {
    for (std::size_t i = begin; i < end; ++i) wall -= p.fx[i] * p.vx[i] + p.fy[i] * p.vy[i];
  }
  const double half_dt = 0.5 * constants_.time_step;
  return {half_dt * hertz, half_dt * damping, half_dt * tangential, half_dt * wall};
}

void EnergyBalanceMeter::add(const StepWork& work) {
  hertz_work_ += work.hertz;
  damping_work_ += work.damping;
  tangential_work_ += work.tangential;
  wall_work_ += work.wall;
}

EnergyBalance EnergyBalanceMeter::balance(double kinetic_energy) const {
  EnergyBalance b;
  b.wall_work = wall_work_;
  b.kinetic_change = kinetic_energy - start_kinetic_;
  b.normal_elastic_change = split_.normal_elastic_energy - start_normal_elastic_;
  b.tangential_elastic_change = split_.tangential_elastic_energy - start_tangential_elastic_;
  // (0.0 - x rather than -x: a frictionless run prints D_t = 0, not -0.)
  b.normal_damping = 0.0 - damping_work_;
  b.tangential_dissipation = 0.0 - tangential_work_ - b.tangential_elastic_change;
  b.hertz_work = hertz_work_;
  b.steps = steps_;
  return b;
}

}  // namespace orowan::kernel
