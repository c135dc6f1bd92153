#include "linear_least_squares.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace orowan::stats {

namespace {

void require_full_rank(const Eigen::ColPivHouseholderQR<Eigen::MatrixXd>& qr, Eigen::Index p) {
  if (qr.rank() < p)
    throw std::invalid_argument("least squares: the design matrix has rank " +
                                std::to_string(qr.rank()) + " < " + std::to_string(p) +
                                " parameters (a regressor does not vary over the data)");
}

}  // namespace

Eigen::MatrixXd parameter_covariance(const Eigen::MatrixXd& jacobian, double residual_variance) {
  const Eigen::Index p = jacobian.cols();
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(jacobian);
  require_full_rank(qr, p);
  const Eigen::MatrixXd r_inverse =
      qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>().solve(
          Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd permutation = qr.colsPermutation();
  return residual_variance *
         (permutation * r_inverse * r_inverse.transpose() * permutation.transpose());
}

LinearFit linear_least_squares(const Eigen::MatrixXd& design, const Eigen::VectorXd& values,
                               const Eigen::VectorXd& weights) {
  const Eigen::Index n = design.rows();
  const Eigen::Index p = design.cols();
  if (values.size() != n || weights.size() != n)
    throw std::invalid_argument("least squares: design, values and weights differ in length");
  if (n < p)
    throw std::invalid_argument("least squares: " + std::to_string(n) + " points for " +
                                std::to_string(p) + " parameters");
  const Eigen::VectorXd root_weights = weights.cwiseSqrt();
  const Eigen::MatrixXd weighted_design = root_weights.asDiagonal() * design;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(weighted_design);
  require_full_rank(qr, p);
  LinearFit fit;
  fit.parameters = qr.solve(root_weights.cwiseProduct(values));
  const Eigen::VectorXd residuals = values - design * fit.parameters;
  fit.chi_squared = residuals.cwiseProduct(residuals).dot(weights);
  fit.residual_rms = std::sqrt(residuals.squaredNorm() / static_cast<double>(n));
  fit.degrees_of_freedom = n - p;
  const double residual_variance =
      fit.degrees_of_freedom > 0 ? fit.chi_squared / static_cast<double>(fit.degrees_of_freedom)
                                 : std::numeric_limits<double>::quiet_NaN();
  fit.covariance = parameter_covariance(weighted_design, residual_variance);
  fit.errors = fit.covariance.diagonal().cwiseSqrt();
  return fit;
}

}  // namespace orowan::stats
