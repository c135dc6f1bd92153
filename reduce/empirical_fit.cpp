#include "empirical_fit.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unsupported/Eigen/NonLinearOptimization>
#include <vector>

#include "stats/linear_least_squares.hpp"

namespace orowan::reduce {

std::array<double, 4> EmpiricalModel::regressors(const FrictionSample& sample) {
  const double x = sample.velocity_ratio;
  return {1.0, sample.friction, sample.kappa * std::sqrt(sample.alpha) * x, x * x * x};
}

double EmpiricalModel::mu_b(const FrictionSample& sample) const {
  const std::array<double, 4> phi = regressors(sample);
  double sum = 0.0;
  for (std::size_t k = 0; k < phi.size(); ++k) sum += parameters[k] * phi[k];
  return sum;
}

double EmpiricalModel::rate_term(const FrictionSample& sample) const {
  const std::array<double, 4> phi = regressors(sample);
  return parameters[2] * phi[2] + parameters[3] * phi[3];
}

namespace {

// Residuals r_i = log(sum_k p_k phi_ik) - log(mu_b_i) over the determined terms, in the form
// Eigen's MINPACK port expects (operator() for r, df for dr/dp).
struct LogResiduals {
  Eigen::MatrixXd regressors;  // n x p, determined terms only
  Eigen::VectorXd log_mu_b;

  int inputs() const { return static_cast<int>(regressors.cols()); }
  int values() const { return static_cast<int>(regressors.rows()); }

  // A trial step into model <= 0 gets a huge residual, so LM rejects it and shortens the step.
  static double safe_log(double model) { return std::log(std::max(model, 1e-300)); }

  int operator()(const Eigen::VectorXd& parameters, Eigen::VectorXd& residuals) const {
    const Eigen::VectorXd model = regressors * parameters;
    for (Eigen::Index i = 0; i < model.size(); ++i) residuals(i) = safe_log(model(i)) - log_mu_b(i);
    return 0;
  }
  int df(const Eigen::VectorXd& parameters, Eigen::MatrixXd& jacobian) const {
    const Eigen::VectorXd model = regressors * parameters;
    for (Eigen::Index i = 0; i < model.size(); ++i)
      jacobian.row(i) = regressors.row(i) / std::max(model(i), 1e-300);
    return 0;
  }
};

std::string status_text(Eigen::LevenbergMarquardtSpace::Status status) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (status) {
    case RelativeReductionTooSmall:
      return "converged (relative reduction of the sum of squares)";
    case RelativeErrorTooSmall:
      return "converged (relative change of the parameters)";
    case RelativeErrorAndReductionTooSmall:
      return "converged (sum of squares and parameters)";
    case CosinusTooSmall:
      return "converged (residuals orthogonal to the Jacobian)";
    case TooManyFunctionEvaluation:
      return "stopped: too many function evaluations";
    case FtolTooSmall:
      return "stopped: ftol too small";
    case XtolTooSmall:
      return "stopped: xtol too small";
    case GtolTooSmall:
      return "stopped: gtol too small";
    default:
      return "stopped: improper input";
  }
}

}  // namespace

EmpiricalFit fit_empirical(std::span<const FrictionSample> samples) {
  EmpiricalFit fit;
  fit.run_count = samples.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const FrictionSample& s : samples)
    if (!(s.mu_b > 0.0) || !std::isfinite(s.mu_b) || !std::isfinite(s.friction) ||
        !std::isfinite(s.kappa) || !std::isfinite(s.alpha) || !std::isfinite(s.velocity_ratio))
      throw std::invalid_argument(fmt::format(
          "empirical fit: sample with mu_b = {:g}, mu_p = {:g}, kappa = {:g}, alpha = {:g}, "
          "v_d/v_s = {:g}: mu_b must be positive and every value finite",
          s.mu_b, s.friction, s.kappa, s.alpha, s.velocity_ratio));

  // Terms whose regressor vanishes on every run are not determined by the data.
  std::vector<std::size_t> terms;
  for (std::size_t k = 0; k < 4; ++k) {
    fit.determined[k] = std::any_of(samples.begin(), samples.end(), [k](const FrictionSample& s) {
      return EmpiricalModel::regressors(s)[k] != 0.0;
    });
    if (fit.determined[k]) terms.push_back(k);
    fit.errors[k] = nan;
  }
  const auto n = static_cast<Eigen::Index>(samples.size());
  const auto p = static_cast<Eigen::Index>(terms.size());
  if (n == 0) {
    fit.status = "no single-dislocation run with mu_b > 0 to fit";
    return fit;
  }
  if (n <= p) {
    fit.status = fmt::format("{} runs for {} parameters: not enough to fit", n, p);
    return fit;
  }

  LogResiduals residuals{Eigen::MatrixXd(n, p), Eigen::VectorXd(n)};
  Eigen::VectorXd mu_b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::array<double, 4> phi =
        EmpiricalModel::regressors(samples[static_cast<std::size_t>(i)]);
    for (Eigen::Index j = 0; j < p; ++j)
      residuals.regressors(i, j) = phi[terms[static_cast<std::size_t>(j)]];
    mu_b(i) = samples[static_cast<std::size_t>(i)].mu_b;
    residuals.log_mu_b(i) = std::log(mu_b(i));
  }

  Eigen::VectorXd parameters;
  try {
    parameters = stats::linear_least_squares(residuals.regressors, mu_b, mu_b.cwiseInverse().cwiseAbs2())
                     .parameters;
  } catch (const std::invalid_argument& error) {
    fit.status = error.what();
    return fit;
  }
  // Start inside the domain of the logarithm: the linear fit can predict mu_b <= 0 somewhere.
  if ((residuals.regressors * parameters).minCoeff() <= 0.0) {
    parameters.setZero();
    parameters(0) = mu_b.minCoeff();
  }

  Eigen::LevenbergMarquardt<LogResiduals> solver(residuals);
  solver.parameters.maxfev = 2000;
  solver.parameters.ftol = solver.parameters.xtol = 1e-12;
  const Eigen::LevenbergMarquardtSpace::Status status = solver.minimize(parameters);
  fit.status = status_text(status);
  fit.iterations = static_cast<long>(solver.iter);
  fit.converged = status >= Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall &&
                  status <= Eigen::LevenbergMarquardtSpace::CosinusTooSmall;

  Eigen::VectorXd r(n);
  residuals(parameters, r);
  Eigen::MatrixXd jacobian(n, p);
  residuals.df(parameters, jacobian);
  const double residual_variance = r.squaredNorm() / static_cast<double>(n - p);
  fit.log_residual_rms = std::sqrt(r.squaredNorm() / static_cast<double>(n));
  fit.residual_standard_deviation = std::sqrt(residual_variance);
  const Eigen::MatrixXd covariance = stats::parameter_covariance(jacobian, residual_variance);
  for (Eigen::Index j = 0; j < p; ++j) {
    const std::size_t k = terms[static_cast<std::size_t>(j)];
    fit.model.parameters[k] = parameters(j);
    fit.errors[k] = std::sqrt(covariance(j, j));
  }
  return fit;
}

}  // namespace orowan::reduce
