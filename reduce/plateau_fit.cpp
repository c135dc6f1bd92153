#include "plateau_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "stats/linear_least_squares.hpp"

namespace orowan::reduce {

namespace {

bool matches(const ReducedRun& run, const PlateauSelection& selection) {
  return run.fit_candidate && run.in_regime && std::isfinite(run.mu_b.mean) &&
         (!selection.cells_x || run.cells_x == *selection.cells_x) &&
         (!selection.rows || run.rows == *selection.rows) &&
         (!selection.restitution || std::abs(run.restitution - *selection.restitution) < 1e-12);
}

std::string describe(const PlateauSelection& selection, std::optional<double> shear_rate) {
  std::string text = shear_rate
                         ? fmt::format("single-dislocation runs at shear rate {:g}/s", *shear_rate)
                         : std::string("single-dislocation runs at the lowest shear rate");
  if (selection.cells_x && selection.rows)
    text += fmt::format(", size ({},{})", *selection.cells_x, *selection.rows);
  if (selection.restitution) text += fmt::format(", e = {:g}", *selection.restitution);
  return text;
}

}  // namespace

std::vector<std::size_t> plateau_subset(std::span<const ReducedRun> runs,
                                        const PlateauSelection& selection) {
  double lowest_rate = std::numeric_limits<double>::infinity();
  for (const ReducedRun& run : runs)
    if (matches(run, selection)) lowest_rate = std::min(lowest_rate, run.shear_rate);
  std::vector<std::size_t> subset;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (matches(runs[i], selection) && runs[i].shear_rate == lowest_rate) subset.push_back(i);
  return subset;
}

PlateauFit fit_plateau(std::span<const ReducedRun> runs, const PlateauSelection& selection) {
  PlateauFit fit;
  const std::vector<std::size_t> subset = plateau_subset(runs, selection);
  fit.run_count = subset.size();
  if (subset.empty()) {
    fit.subset = describe(selection, std::nullopt);
    fit.reason = "no run in the single-dislocation regime matches the selection";
    return fit;
  }
  fit.shear_rate = runs[subset.front()].shear_rate;
  fit.subset = describe(selection, fit.shear_rate);
  std::set<double> frictions;
  for (const std::size_t i : subset) frictions.insert(runs[i].friction);
  if (frictions.size() < 2 || subset.size() < 3) {
    fit.reason = fmt::format("{} run(s) with {} distinct mu_p: need 3 runs and 2 mu_p values",
                             subset.size(), frictions.size());
    return fit;
  }

  const auto n = static_cast<Eigen::Index>(subset.size());
  Eigen::MatrixXd design(n, 2);
  Eigen::VectorXd values(n), weights(n);
  fit.weighted = true;
  for (Eigen::Index k = 0; k < n; ++k) {
    const ReducedRun& run = runs[subset[static_cast<std::size_t>(k)]];
    design(k, 0) = 1.0;
    design(k, 1) = run.friction;
    values(k) = run.mu_b.mean;
    fit.weighted = fit.weighted && run.mu_b.reliable && run.mu_b.error > 0.0;
    weights(k) = fit.weighted ? 1.0 / (run.mu_b.error * run.mu_b.error) : 1.0;
  }
  if (!fit.weighted) weights.setOnes();
  const stats::LinearFit linear = stats::linear_least_squares(design, values, weights);
  fit.determined = true;
  fit.mu_0 = linear.parameters(0);
  fit.mu_0_error = linear.errors(0);
  fit.slope = linear.parameters(1);
  fit.slope_error = linear.errors(1);
  fit.residual_rms = linear.residual_rms;
  return fit;
}

}  // namespace orowan::reduce
