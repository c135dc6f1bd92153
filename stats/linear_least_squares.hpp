#pragma once
// Weighted linear least squares y ~ X p with parameter covariance.
//
// Minimises chi^2 = sum_i w_i (y_i - (X p)_i)^2 by a column-pivoted QR of sqrt(W) X (stable
// for badly scaled columns). Parameter covariance: s^2 (X^T W X)^{-1} with the residual
// variance s^2 = chi^2 / (n - p), i.e. the weights fix only the relative scatter of the points
// and the overall scale comes from the fit itself (as scipy's curve_fit with
// absolute_sigma=False): with n = p, s^2 is undefined and the errors are NaN.

#include <Eigen/Dense>

namespace orowan::stats {

struct LinearFit {
  Eigen::VectorXd parameters;
  Eigen::MatrixXd covariance;   // s^2 (X^T W X)^{-1}
  Eigen::VectorXd errors;       // sqrt(diag(covariance))
  double chi_squared = 0.0;     // sum_i w_i r_i^2
  double residual_rms = 0.0;    // sqrt(sum_i r_i^2 / n), unweighted
  long degrees_of_freedom = 0;  // n - p
};

// Throws std::invalid_argument if the sizes disagree, n < p or X is rank deficient.
LinearFit linear_least_squares(const Eigen::MatrixXd& design, const Eigen::VectorXd& values,
                               const Eigen::VectorXd& weights);

// s^2 (J^T J)^{-1} for a (weighted) design or Jacobian J of full column rank, from its QR
// (J P = Q R: (J^T J)^{-1} = P R^{-1} R^{-T} P^T), without forming J^T J, whose condition
// number is the square of J's. Throws std::invalid_argument if J is rank deficient.
Eigen::MatrixXd parameter_covariance(const Eigen::MatrixXd& jacobian, double residual_variance);

}  // namespace orowan::stats
