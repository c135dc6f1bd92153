#include "reduction.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

namespace orowan::reduce {

namespace {

FrictionSample friction_sample(const ReducedRun& run) {
  return {run.mu_b.mean, run.friction, run.kappa, run.alpha, run.velocity_ratio};
}

void fit_empirical_model(Reduction& reduction) {
  std::vector<FrictionSample> samples;
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < reduction.runs.size(); ++i) {
    const ReducedRun& run = reduction.runs[i];
    if (run.fit_candidate && run.in_regime && run.mu_b.mean > 0.0 && std::isfinite(run.mu_b.mean)) {
      samples.push_back(friction_sample(run));
      used.push_back(i);
    }
  }
  reduction.empirical = fit_empirical(samples);
  const bool fitted = reduction.empirical.converged;
  for (const std::size_t i : used) reduction.runs[i].in_empirical_fit = fitted;
  for (ReducedRun& run : reduction.runs) {
    const double nan = std::nan("");
    run.empirical_mu_b = fitted ? reduction.empirical.model.mu_b(friction_sample(run)) : nan;
    run.empirical_rate_term =
        fitted ? reduction.empirical.model.rate_term(friction_sample(run)) : nan;
  }
}

void measure_collapse(Reduction& reduction) {
  std::vector<double> velocity_ratio, inertial, mu_b;
  std::vector<long> group;
  std::map<std::pair<double, double>, long> labels;  // (mu_p, e) -> group label
  for (const ReducedRun& run : reduction.runs) {
    if (!run.fit_candidate || !(run.mu_b.mean > 0.0) || !std::isfinite(run.mu_b.mean) ||
        !(run.inertial_number > 0.0))
      continue;
    velocity_ratio.push_back(run.velocity_ratio);
    inertial.push_back(run.inertial_number);
    mu_b.push_back(run.mu_b.mean);
    const auto key = std::make_pair(run.friction, run.restitution);
    group.push_back(labels.emplace(key, static_cast<long>(labels.size())).first->second);
  }
  const int degree = reduction.options.collapse_degree;
  reduction.collapse_velocity_ratio = collapse_quality(velocity_ratio, mu_b, group, degree);
  reduction.collapse_inertial = collapse_quality(inertial, mu_b, group, degree);
}

}  // namespace

Reduction fit_reduced_runs(std::vector<ReducedRun> runs, const ReductionOptions& options) {
  Reduction reduction;
  reduction.options = options;
  reduction.runs = std::move(runs);
  for (ReducedRun& run : reduction.runs) {
    run.fit_candidate = run.numerically_valid || options.include_invalid;
    run.in_regime = options.regime == RegimeSource::measured ? run.measured_single_dislocation
                                                             : run.single_dislocation;
    if (!run.numerically_valid) ++reduction.invalid;
    if (!run.fit_candidate) ++reduction.left_out;
    RegimeAgreement& agreement = reduction.regime_agreement;
    if (run.measured_single_dislocation && run.single_dislocation) ++agreement.both;
    if (run.measured_single_dislocation && !run.single_dislocation) ++agreement.measured_only;
    if (!run.measured_single_dislocation && run.single_dislocation) ++agreement.proxy_only;
    if (!run.measured_single_dislocation && !run.single_dislocation) ++agreement.neither;
  }

  reduction.plateau = fit_plateau(reduction.runs, options.plateau);
  if (reduction.plateau.determined)
    for (const std::size_t i : plateau_subset(reduction.runs, options.plateau))
      reduction.runs[i].in_plateau_fit = true;
  std::set<std::tuple<int, int, double>> groups;
  for (const ReducedRun& run : reduction.runs)
    groups.emplace(static_cast<int>(run.cells_x), static_cast<int>(run.rows), run.restitution);
  for (const auto& [cells_x, rows, restitution] : groups)
    reduction.plateau_by_size_and_restitution.push_back(
        fit_plateau(reduction.runs, PlateauSelection{cells_x, rows, restitution}));

  fit_empirical_model(reduction);
  measure_collapse(reduction);
  return reduction;
}

Reduction reduce_store(const std::string& path, const ReductionOptions& options,
                       const StoreReader::LegacyMaterial& legacy_material) {
  const StoreReader store(path, legacy_material);
  const StoreRunCounts& counts = store.counts();
  spdlog::info("{}: {} shear runs done, {} pending, {} running, {} failed", path, counts.shear_done,
               counts.shear_pending, counts.shear_running, counts.shear_failed);
  std::vector<ReducedRun> runs;
  runs.reserve(store.done_shear_runs().size());
  for (const ShearRun& run : store.done_shear_runs()) {
    try {
      runs.push_back(reduce_run(run, store.series(run), store.material(), options.settings));
    } catch (const std::invalid_argument& error) {
      spdlog::warn("{}: run {} left out: {}", path, run.id, error.what());
    }
  }
  Reduction reduction = fit_reduced_runs(std::move(runs), options);
  reduction.counts = counts;
  return reduction;
}

}  // namespace orowan::reduce
