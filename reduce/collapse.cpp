#include "collapse.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "stats/linear_least_squares.hpp"

namespace orowan::reduce {

namespace {

struct GroupSums {
  double residual_squares = 0.0, total_squares = 0.0;
  long residual_dof = 0, total_dof = 0;
};

// Fits the master curve of one group; false if the group is too small for it.
bool fit_group(const std::vector<double>& log_x, const std::vector<double>& log_mu, int degree,
               GroupSums& sums) {
  const std::set<double> distinct(log_x.begin(), log_x.end());
  const int used_degree = std::min<int>(degree, static_cast<int>(distinct.size()) - 1);
  const auto n = static_cast<Eigen::Index>(log_x.size());
  const Eigen::Index p = used_degree + 1;
  if (used_degree < 1 || n <= p) return false;
  // Centre and scale log x so that the powers stay well conditioned.
  // Copies, not maps of the std::vector storage: Eigen's vectorised sums start at the first
  // 32-byte boundary of their operand, so over a map the order of summation (and the last bit
  // of the result) would follow the heap layout of the build. Eigen's own vectors are aligned.
  const Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(log_x.data(), n);
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(log_mu.data(), n);
  const double centre = u.mean();
  const double scale = (u.array() - centre).abs().maxCoeff();
  Eigen::MatrixXd design(n, p);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = (u(i) - centre) / scale;
    double power = 1.0;
    for (Eigen::Index k = 0; k < p; ++k, power *= t) design(i, k) = power;
  }
  const stats::LinearFit curve = stats::linear_least_squares(design, y, Eigen::VectorXd::Ones(n));
  sums.residual_squares += curve.chi_squared;
  sums.residual_dof += n - p;
  sums.total_squares += (y.array() - y.mean()).square().sum();
  sums.total_dof += n - 1;
  return true;
}

}  // namespace

CollapseQuality collapse_quality(std::span<const double> x, std::span<const double> mu_b,
                                 std::span<const long> group, int degree) {
  if (x.size() != mu_b.size() || x.size() != group.size())
    throw std::invalid_argument("collapse_quality: x, mu_b and group differ in length");
  std::map<long, std::pair<std::vector<double>, std::vector<double>>> groups;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0) || !(mu_b[i] > 0.0) || !std::isfinite(x[i]) || !std::isfinite(mu_b[i]))
      throw std::invalid_argument(
          fmt::format("collapse_quality: x = {:g}, mu_b = {:g}: both must be positive and finite",
                      x[i], mu_b[i]));
    groups[group[i]].first.push_back(std::log(x[i]));
    groups[group[i]].second.push_back(std::log(mu_b[i]));
  }
  CollapseQuality collapse;
  GroupSums sums;
  for (const auto& [label, values] : groups) {
    if (fit_group(values.first, values.second, degree, sums)) {
      ++collapse.group_count;
      collapse.run_count += values.first.size();
    } else {
      collapse.skipped_runs += values.first.size();
    }
  }
  if (collapse.group_count == 0) {
    collapse.reason = fmt::format(
        "no group of runs has more runs than master-curve parameters and 2 distinct x "
        "({} runs in {} groups)",
        x.size(), groups.size());
    return collapse;
  }
  if (!(sums.total_squares > 0.0)) {
    collapse.reason = "log mu_b does not vary inside the groups";
    return collapse;
  }
  collapse.residual_standard_deviation =
      std::sqrt(sums.residual_squares / static_cast<double>(sums.residual_dof));
  collapse.quality = collapse.residual_standard_deviation /
                     std::sqrt(sums.total_squares / static_cast<double>(sums.total_dof));
  collapse.determined = true;
  return collapse;
}

}  // namespace orowan::reduce
