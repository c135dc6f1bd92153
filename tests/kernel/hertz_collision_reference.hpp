#pragma once
// Independent reference for a head-on collision of two spheres under the Hertz-Tsuji law:
// a fourth-order Runge-Kutta integration of the relative normal motion
//   m_eff xi'' = -F_n,   F_n = k_n xi^{3/2} + eta(xi) xi',   eta = kappa sqrt(m_eff k_n sqrt(xi)),
// from first touch (xi = 0, xi' = v) until the spheres separate (xi = 0 again, found by
// bisection on the last step). It shares nothing with the kernel but the constants: no pair
// loop, no Verlet, no time step of the kernel. With 1e5 steps per contact it is converged to
// ~1e-7 in the restitution (the xi^{1/4} damping is not smooth at touch; checked in
// collision_test.cpp against a 4x finer step).

#include <algorithm>
#include <cmath>

namespace orowan::kernel::test {

struct CollisionLaw {
  double pair_mass = 0.0;            // m_eff [kg]
  double normal_stiffness = 0.0;     // k_n [N/m^{3/2}]
  double damping_coefficient = 0.0;  // kappa(e) [-]
};

struct CollisionOutcome {
  double restitution = 0.0;       // -xi'(end) / xi'(start)
  double contact_time = 0.0;      // [s]
  double normal_impulse = 0.0;    // int F_n dt [N s] (= m_eff (1 + e) v)
  double absolute_impulse = 0.0;  // int |F_n| dt [N s]; > normal_impulse when F_n < 0 at the end
  double max_overlap = 0.0;       // [m]
};

// `steps_per_contact`: the step is (estimated elastic contact time) / steps_per_contact.
inline CollisionOutcome integrate_collision(const CollisionLaw& law, double approach_speed,
                                            int steps_per_contact) {
  struct State {
    double overlap, rate, impulse, absolute_impulse;
  };
  const double damping_prefactor =
      law.damping_coefficient * std::sqrt(law.pair_mass * law.normal_stiffness);
  const auto force = [&](double overlap, double rate) {
    const double xi = std::max(overlap, 0.0);
    return law.normal_stiffness * xi * std::sqrt(xi) +
           damping_prefactor * std::sqrt(std::sqrt(xi)) * rate;
  };
  const auto derivative = [&](const State& s) {
    const double f = force(s.overlap, s.rate);
    return State{s.rate, -f / law.pair_mass, f, std::fabs(f)};
  };
  const auto rk4_step = [&](const State& s, double h) {
    const auto add = [](const State& a, const State& k, double c) {
      return State{a.overlap + c * k.overlap, a.rate + c * k.rate, a.impulse + c * k.impulse,
                   a.absolute_impulse + c * k.absolute_impulse};
    };
    const State k1 = derivative(s);
    const State k2 = derivative(add(s, k1, h / 2));
    const State k3 = derivative(add(s, k2, h / 2));
    const State k4 = derivative(add(s, k3, h));
    return State{s.overlap + h / 6 * (k1.overlap + 2 * k2.overlap + 2 * k3.overlap + k4.overlap),
                 s.rate + h / 6 * (k1.rate + 2 * k2.rate + 2 * k3.rate + k4.rate),
                 s.impulse + h / 6 * (k1.impulse + 2 * k2.impulse + 2 * k3.impulse + k4.impulse),
                 s.absolute_impulse + h / 6 *
                                          (k1.absolute_impulse + 2 * k2.absolute_impulse +
                                           2 * k3.absolute_impulse + k4.absolute_impulse)};
  };

  // Elastic Hertz contact time ~ 3.2 xi_max / v sets the step.
  const double max_overlap_estimate =
      std::pow(1.25 * law.pair_mass * approach_speed * approach_speed / law.normal_stiffness, 0.4);
  const double h = 3.2 * max_overlap_estimate / approach_speed / steps_per_contact;

  State s{0.0, approach_speed, 0.0, 0.0};
  CollisionOutcome out;
  double time = 0.0;
  for (long step = 0; step < 100L * steps_per_contact; ++step) {
    const State next = rk4_step(s, h);
    if (next.overlap < 0.0 && step > 0) {
      // Separation within this step: bisect for the sub-step that lands on xi = 0.
      double lo = 0.0, hi = h;
      for (int iteration = 0; iteration < 100; ++iteration) {
        const double mid = 0.5 * (lo + hi);
        (rk4_step(s, mid).overlap > 0.0 ? lo : hi) = mid;
      }
      const State end = rk4_step(s, 0.5 * (lo + hi));
      out.restitution = -end.rate / approach_speed;
      out.contact_time = time + 0.5 * (lo + hi);
      out.normal_impulse = end.impulse;
      out.absolute_impulse = end.absolute_impulse;
      return out;
    }
    s = next;
    time += h;
    out.max_overlap = std::max(out.max_overlap, s.overlap);
  }
  return out;  // never separated (restitution 0): reported as such
}

}  // namespace orowan::kernel::test
