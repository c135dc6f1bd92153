#pragma once
// Global empirical representation of the steady friction in the single-dislocation regime:
//
//   mu_b = mu_0 + c_mu mu_p + c_0 kappa(e) alpha^{1/2} (v_d/v_s) + c_1 (v_d/v_s)^3
//
// a floor, the particle friction the core transmits, viscous (Tsuji) damping of the gliding
// core linear in its speed, and the cubic rise as v_d approaches the sound speed. Fitted by
// least squares on log mu_b (every run weighs by its relative deviation, so the low-rate
// plateau at mu_b ~ 1e-3 counts as much as the fast runs at mu_b ~ 0.1) with Eigen's
// Levenberg-Marquardt (unsupported/Eigen/NonLinearOptimization, MINPACK lmder), started from
// the linear least-squares solution weighted by 1/mu_b^2 (the same objective to first order).
// Parameter errors: s^2 (J^T J)^{-1} at the optimum, J the Jacobian of the log residuals,
// s^2 = sum r_i^2 / (n - p). The study reports mu_0 = 2.3e-4, c_mu = 2.0, c_0 = 0.33,
// c_1 = 0.72 on its full grid.
//
// A term whose regressor is zero on every run (e.g. mu_p = 0 throughout) cannot be fitted: it
// is fixed at 0 and reported as not determined.

#include <array>
#include <span>
#include <string>

namespace orowan::reduce {

struct FrictionSample {
  double mu_b = 0.0;
  double friction = 0.0;  // mu_p
  double kappa = 0.0;     // Tsuji kappa(e)
  double alpha = 0.0;
  double velocity_ratio = 0.0;  // v_d / v_s
};

struct EmpiricalModel {
  // mu_0, c_mu, c_0, c_1
  std::array<double, 4> parameters{};
  static constexpr std::array<const char*, 4> names{"mu_0", "c_mu", "c_0", "c_1"};
  // The study's values, printed beside the fit.
  static constexpr std::array<double, 4> study{2.3e-4, 2.0, 0.33, 0.72};

  // The four regressors 1, mu_p, kappa alpha^{1/2} (v_d/v_s), (v_d/v_s)^3.
  static std::array<double, 4> regressors(const FrictionSample& sample);
  double mu_b(const FrictionSample& sample) const;
  // The rate-dependent part c_0 kappa alpha^{1/2} (v_d/v_s) + c_1 (v_d/v_s)^3: the "fitted rate
  // variable" on which mu_b - c_mu mu_p collapses onto mu_0 + it.
  double rate_term(const FrictionSample& sample) const;
};

struct EmpiricalFit {
  bool converged = false;
  std::string status;  // Levenberg-Marquardt's stopping reason, or the error
  EmpiricalModel model;
  std::array<double, 4> errors{};  // NaN for a term not determined
  std::array<bool, 4> determined{};
  std::size_t run_count = 0;
  double log_residual_rms = 0.0;             // sqrt(sum r_i^2 / n), r_i = log(model_i / mu_b_i)
  double residual_standard_deviation = 0.0;  // s = sqrt(sum r_i^2 / (n - p))
  long iterations = 0;
};

// Throws std::invalid_argument if a sample has mu_b <= 0 or non-finite inputs.
EmpiricalFit fit_empirical(std::span<const FrictionSample> samples);

}  // namespace orowan::reduce
