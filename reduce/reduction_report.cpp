#include "reduction_report.hpp"

#include <fmt/format.h>

#include <cmath>

namespace orowan::reduce {

namespace {

// "1.23e-03 +- 4.5e-05", with a flag for errors too short a series cannot support.
std::string with_error(double value, double error) {
  return fmt::format("{:.3e} +- {:.1e}", value, error);
}

// One line per run by `append_row`, at most max_rows of them, then how many the CSV holds more.
template <class AppendRow>
void append_rows(std::string& text, const std::vector<ReducedRun>& runs, std::size_t max_rows,
                 const AppendRow& append_row) {
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (k == max_rows) {
      text += fmt::format("... {} more runs in the CSV file\n", runs.size() - max_rows);
      return;
    }
    append_row(runs[k]);
  }
}

void append_table(std::string& text, const Reduction& reduction, std::size_t max_rows) {
  const auto& runs = reduction.runs;
  text += fmt::format(
      "\nReduced table ({} runs; steady window: final {:g}% of each series; "
      "'*' = error unreliable, series too short for block averaging;\n"
      " blk = records per block of the block-averaged error of mu_b; 1-d = one dislocation by "
      "the proxy N(6-Z)a^1.5 <= 0.5)\n",
      runs.size(), 100.0 * reduction.options.settings.window_fraction);
  text +=
      fmt::format("{:>9} {:>5} {:>10} {:>8} {:>11} {:>9} {:>21} {:>4} {:>9} {:>9} {:>11} {:>4}\n",
                  "size", "alpha", "shear_rate", "friction", "restitution", "v_d/v_s", "mu_b",
                  "blk", "I", "N(6-Z)", "N(6-Z)a^1.5", "1-d");
  append_rows(text, runs, max_rows, [&](const ReducedRun& run) {
    text += fmt::format(
        "{:>9} {:>5.3f} {:>10.3g} {:>8.0e} {:>11.2f} {:>9.3e} {:>20}{:1} {:>4} {:>9.3e} {:>9.2f} "
        "{:>11.3f} {:>4}\n",
        fmt::format("({},{})", run.cells_x, run.rows), run.alpha, run.shear_rate, run.friction,
        run.restitution, run.velocity_ratio, with_error(run.mu_b.mean, run.mu_b.error),
        run.mu_b.reliable ? "" : "*", run.mu_b.block_size, run.inertial_number,
        run.coordination_deficit.mean, run.scaled_deficit, run.single_dislocation ? "yes" : "no");
  });
}

void append_plateau(std::string& text, const PlateauFit& fit, const std::string& indent) {
  if (!fit.determined) {
    text += fmt::format("{}{}: not fitted: {}\n", indent, fit.subset, fit.reason);
    return;
  }
  text += fmt::format("{}{} ({} runs, {}): mu_0 = {}, c = {:.3f} +- {:.3f}, rms residual {:.2e}\n",
                      indent, fit.subset, fit.run_count, fit.weighted ? "weighted" : "unweighted",
                      with_error(fit.mu_0, fit.mu_0_error), fit.slope, fit.slope_error,
                      fit.residual_rms);
}

void append_empirical(std::string& text, const EmpiricalFit& fit) {
  text += fmt::format(
      "\nEmpirical fit, least squares on log mu_b over {} single-dislocation runs:\n"
      "  mu_b = mu_0 + c_mu mu_p + c_0 kappa alpha^(1/2) (v_d/v_s) + c_1 (v_d/v_s)^3\n"
      "  Levenberg-Marquardt: {}{}\n",
      fit.run_count, fit.status,
      fit.iterations > 0 ? fmt::format(" after {} iterations", fit.iterations) : "");
  if (!fit.converged) return;
  text += fmt::format("  {:>5} {:>24} {:>10}\n", "", "fit", "study");
  for (std::size_t k = 0; k < EmpiricalModel::names.size(); ++k) {
    const std::string value = fit.determined[k] ? with_error(fit.model.parameters[k], fit.errors[k])
                                                : std::string("not determined (fixed 0)");
    text += fmt::format("  {:>5} {:>24} {:>10.3g}\n", EmpiricalModel::names[k], value,
                        EmpiricalModel::study[k]);
  }
  text += fmt::format("  residual: rms of log(model/mu_b) = {:.3f} (s = {:.3f})\n",
                      fit.log_residual_rms, fit.residual_standard_deviation);
}

void append_collapse(std::string& text, const std::string& name, const CollapseQuality& collapse) {
  if (!collapse.determined) {
    text += fmt::format("  {:>8}: not determined: {}\n", name, collapse.reason);
    return;
  }
  text += fmt::format(
      "  {:>8}: Q = {:.3f}  (residual sd of log mu_b {:.3f}; {} runs in {} "
      "groups, {} runs in groups too small)\n",
      name, collapse.quality, collapse.residual_standard_deviation, collapse.run_count,
      collapse.group_count, collapse.skipped_runs);
}

}  // namespace

void append_validity(std::string& text, const Reduction& reduction, std::size_t max_rows) {
  text += fmt::format(
      "\nValidity (docs/reduce.md): {} of {} runs numerically valid; {} left out of the fits{}\n",
      reduction.runs.size() - reduction.invalid, reduction.runs.size(), reduction.left_out,
      reduction.options.include_invalid ? " (--include-invalid)" : "");
  std::size_t shown = 0;
  for (const ReducedRun& run : reduction.runs) {
    if (run.numerically_valid) continue;
    if (shown++ == max_rows) {
      text += "  ... more in the CSV file (column validity_reason)\n";
      break;
    }
    text += fmt::format("  ({},{}) alpha {} shear_rate {:g} friction {:g} restitution {:g}: {}\n",
                        run.cells_x, run.rows, run.alpha, run.shear_rate, run.friction,
                        run.restitution, run.validity_reason);
  }
}

void append_glide(std::string& text, const Reduction& reduction, std::size_t max_rows) {
  const auto& runs = reduction.runs;
  text += fmt::format(
      "\nMeasured dislocation against Orowan's relation v_d = L H shear_rate / b "
      "(v_d_measured: glide of the core relative to the upper half; disl: dislocations seen; "
      "1-d: one dislocation, measured or by the proxy)\n");
  text += fmt::format("{:>9} {:>5} {:>10} {:>8} {:>11} {:>9} {:>22} {:>5} {:>9} {:>9} {:>6}\n",
                      "size", "alpha", "shear_rate", "friction", "restitution", "v_d/v_s",
                      "v_d_measured/v_d", "disl", "passes", "measured", "proxy");
  append_rows(text, runs, max_rows, [&](const ReducedRun& run) {
    text += fmt::format(
        "{:>9} {:>5.3f} {:>10.3g} {:>8.0e} {:>11.2f} {:>9.3e} {:>22} {:>5g} {:>9.1f} {:>9} {:>6}\n",
        fmt::format("({},{})", run.cells_x, run.rows), run.alpha, run.shear_rate, run.friction,
        run.restitution, run.velocity_ratio,
        fmt::format("{:.4f} +- {:.4f}", run.v_d_measured_over_orowan,
                    run.v_d_measured_over_orowan_error),
        run.dislocations, run.passes, run.measured_single_dislocation ? "1-d" : "-",
        run.single_dislocation ? "1-d" : "-");
  });
  const RegimeAgreement& a = reduction.regime_agreement;
  text += fmt::format(
      "\nSingle-dislocation regime, measured (one cluster at v_d) against the proxy "
      "N(6-Z) alpha^{{3/2}} <= {:g}; the fits use the {} regime:\n"
      "                 proxy yes  proxy no\n"
      "  measured yes   {:>9}  {:>8}\n"
      "  measured no    {:>9}  {:>8}\n",
      reduction.options.settings.regime_threshold,
      reduction.options.regime == RegimeSource::measured ? "measured" : "proxy", a.both,
      a.measured_only, a.proxy_only, a.neither);
}

std::string format_report(const Reduction& reduction, std::size_t max_table_rows) {
  std::string text;
  append_table(text, reduction, max_table_rows);
  append_validity(text, reduction, max_table_rows);
  append_glide(text, reduction, max_table_rows);
  text += fmt::format(
      "\nPlateau fit mu_b = mu_0 + c mu_p (study, (400,40), e = 0.4: mu_0 = "
      "{:g}, c = {:g}):\n",
      study_plateau_mu_0, study_plateau_slope);
  append_plateau(text, reduction.plateau, "  ");
  if (reduction.plateau_by_size_and_restitution.size() > 1) {
    text += "  by size and e:\n";
    for (const PlateauFit& fit : reduction.plateau_by_size_and_restitution)
      append_plateau(text, fit, "    ");
  }
  append_empirical(text, reduction.empirical);
  text += fmt::format(
      "\nCollapse quality Q of log mu_b about a master curve (degree-{} polynomial in log x, "
      "runs grouped by mu_p and e; 0 = perfect collapse, 1 = no organisation):\n",
      reduction.options.collapse_degree);
  append_collapse(text, "v_d/v_s", reduction.collapse_velocity_ratio);
  append_collapse(text, "I", reduction.collapse_inertial);
  return text;
}

}  // namespace orowan::reduce
