#include "reduce/claims/statistic.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "reduce/collapse.hpp"
#include "reduce/empirical_fit.hpp"
#include "stats/linear_least_squares.hpp"

namespace orowan::reduce::claims {

namespace {

using Rows = std::vector<const RunRow*>;

// The error of `expression` at `row`: the column `<c>_error` when the expression is the
// single column c and the table has it; NaN otherwise.
double error_of(const Expression& expression, const RunRow& row) {
  const std::string* column = expression.single_column();
  if (column == nullptr || !row.has(*column + "_error")) return std::nan("");
  return row.number(*column + "_error");
}

std::string run_text(const RunRow& row) {
  return fmt::format("{} alpha {} rate {} mu_p {} e {}", row.size(), row.text("alpha"),
                     row.text("shear_rate"), row.text("friction"), row.text("restitution"));
}

Measurement undetermined(std::string reason, std::size_t rows) {
  Measurement measurement;
  measurement.reason = std::move(reason);
  measurement.rows = rows;
  return measurement;
}

Measurement value_at_cell(const Expression& of, const Rows& rows, const std::string& what) {
  if (rows.size() != 1)
    return undetermined(fmt::format("{} selects {} runs, expected exactly 1", what, rows.size()),
                        rows.size());
  Measurement measurement;
  measurement.determined = true;
  measurement.rows = 1;
  measurement.value = of.evaluate(*rows[0]);
  measurement.error = error_of(of, *rows[0]);
  measurement.details = fmt::format("{} at {}", of.text(), run_text(*rows[0]));
  if (!std::isfinite(measurement.value))
    return undetermined(fmt::format("{} is not finite at {}", of.text(), run_text(*rows[0])), 1);
  return measurement;
}

Measurement ratio(const Claim& claim, const std::vector<NamedTable>& tables) {
  const StatisticSpec& spec = claim.statistic;
  const Measurement top = value_at_cell(
      spec.of, select_rows(tables, narrowed(claim.selection, *spec.numerator)), "the numerator");
  const Measurement bottom =
      value_at_cell(spec.of, select_rows(tables, narrowed(claim.selection, *spec.denominator)),
                    "the denominator");
  if (!top.determined) return top;
  if (!bottom.determined) return bottom;
  Measurement measurement;
  measurement.determined = true;
  measurement.rows = 2;
  measurement.value = top.value / bottom.value;
  measurement.error =
      std::abs(measurement.value) * std::hypot(top.error / top.value, bottom.error / bottom.value);
  measurement.details = fmt::format("{} / {}", top.details, bottom.details);
  return measurement;
}

Measurement range(const Expression& of, const Rows& rows) {
  if (rows.empty()) return undetermined("no run selected", 0);
  Measurement measurement;
  double low = INFINITY, high = -INFINITY;
  for (const RunRow* row : rows) {
    const double value = of.evaluate(*row);
    if (!std::isfinite(value)) continue;
    low = std::min(low, value);
    high = std::max(high, value);
    ++measurement.rows;
  }
  if (measurement.rows == 0)
    return undetermined(fmt::format("{} is not finite on any run", of.text()), rows.size());
  measurement.determined = true;
  measurement.interval = {low, high};
  measurement.value = high;
  measurement.details = fmt::format("{} over {} runs", of.text(), measurement.rows);
  return measurement;
}

// Linear least squares y = p0 + p1 x (power: in logs), weighted by 1/error(y)^2 when every run
// has a positive finite error of y and the claim asks for weights.
Measurement fit_line(const StatisticSpec& spec, const Rows& rows) {
  const bool logarithmic = spec.model == FitModel::power;
  std::vector<double> xs, ys, errors;
  for (const RunRow* row : rows) {
    const double x = spec.x.evaluate(*row), y = spec.y.evaluate(*row);
    if (!std::isfinite(x) || !std::isfinite(y) || (logarithmic && (x <= 0 || y <= 0))) continue;
    xs.push_back(logarithmic ? std::log(x) : x);
    ys.push_back(logarithmic ? std::log(y) : y);
    const double error = error_of(spec.y, *row);
    errors.push_back(logarithmic ? error / y : error);
  }
  const std::size_t n = xs.size();
  if (n < 3)
    return undetermined(
        fmt::format("{} point(s) for a 2-parameter fit: it needs 3 for an error", n), n);
  if (std::set<double>(xs.begin(), xs.end()).size() < 2)
    return undetermined(fmt::format("{} takes one value on the {} runs", spec.x.text(), n), n);
  const bool weighted = spec.weighted && std::all_of(errors.begin(), errors.end(), [](double e) {
                          return std::isfinite(e) && e > 0;
                        });
  Eigen::MatrixXd design(n, 2);
  Eigen::VectorXd values(n), weights(n);
  for (std::size_t i = 0; i < n; ++i) {
    design(i, 0) = 1.0;
    design(i, 1) = xs[i];
    values(i) = ys[i];
    weights(i) = weighted ? 1.0 / (errors[i] * errors[i]) : 1.0;
  }
  const stats::LinearFit fit = stats::linear_least_squares(design, values, weights);
  const bool second = spec.parameter == "slope" || spec.parameter == "exponent";
  Measurement measurement;
  measurement.determined = true;
  measurement.rows = n;
  measurement.value = fit.parameters(second ? 1 : 0);
  measurement.error = fit.errors(second ? 1 : 0);
  if (spec.parameter == "prefactor") {
    measurement.value = std::exp(measurement.value);
    measurement.error *= measurement.value;
  }
  measurement.details = fmt::format(
      "{} fit of {} against {} over {} runs ({}; chi^2/dof {}): {} = {}",
      logarithmic ? "power" : "linear", spec.y.text(), spec.x.text(), n,
      weighted ? "weighted by 1/error^2" : "unweighted",
      format_value(fit.chi_squared / static_cast<double>(fit.degrees_of_freedom)),
      second ? (logarithmic ? "prefactor" : "intercept") : (logarithmic ? "exponent" : "slope"),
      format_value(logarithmic && second ? std::exp(fit.parameters(0))
                                         : fit.parameters(second ? 0 : 1)));
  return measurement;
}

Measurement fit_law(const StatisticSpec& spec, const Rows& rows) {
  std::vector<FrictionSample> samples;
  for (const RunRow* row : rows) {
    FrictionSample sample{row->number("mu_b"), row->number("friction"), row->number("kappa"),
                          row->number("alpha"), row->number("v_d_over_v_s")};
    if (std::isfinite(sample.mu_b) && sample.mu_b > 0) samples.push_back(sample);
  }
  if (samples.size() < 5)
    return undetermined(
        fmt::format("{} runs for a 4-parameter fit: it needs 5 for an error", samples.size()),
        samples.size());
  const EmpiricalFit fit = fit_empirical(samples);
  const auto& names = EmpiricalModel::names;
  const std::size_t index = std::find(names.begin(), names.end(), spec.parameter) - names.begin();
  if (!fit.converged)
    return undetermined("the fit did not converge: " + fit.status, samples.size());
  if (!fit.determined[index])
    return undetermined(
        fmt::format("{} is not determined: its regressor is 0 on every run", spec.parameter),
        samples.size());
  Measurement measurement;
  measurement.determined = true;
  measurement.rows = samples.size();
  measurement.value = fit.model.parameters[index];
  measurement.error = fit.errors[index];
  measurement.details = fmt::format(
      "empirical law over {} runs (mu_0 {}, c_mu {}, c_0 {}, c_1 {}; rms of log(model/mu_b) {})",
      samples.size(), format_value(fit.model.parameters[0]), format_value(fit.model.parameters[1]),
      format_value(fit.model.parameters[2]), format_value(fit.model.parameters[3]),
      format_value(fit.log_residual_rms));
  return measurement;
}

Measurement collapse(const StatisticSpec& spec, const Rows& rows) {
  // The same runs for every variable: those where all are positive and finite.
  std::vector<const RunRow*> used;
  for (const RunRow* row : rows) {
    bool usable = row->number("mu_b") > 0 && std::isfinite(row->number("mu_b"));
    usable = usable && spec.variable.evaluate(*row) > 0;
    for (const Expression& x : spec.baselines) usable = usable && x.evaluate(*row) > 0;
    if (usable) used.push_back(row);
  }
  std::vector<double> mu_b;
  std::vector<long> groups;
  std::map<std::vector<double>, long> group_labels;
  for (const RunRow* row : used) {
    mu_b.push_back(row->number("mu_b"));
    std::vector<double> key;
    for (const std::string& column : spec.group_by) key.push_back(row->number(column));
    groups.push_back(
        group_labels.emplace(key, static_cast<long>(group_labels.size())).first->second);
  }
  const auto quality = [&](const Expression& x) {
    std::vector<double> values;
    for (const RunRow* row : used) values.push_back(x.evaluate(*row));
    return collapse_quality(values, mu_b, groups, spec.degree);
  };
  const CollapseQuality own = quality(spec.variable);
  if (!own.determined) return undetermined("Q not determined: " + own.reason, used.size());
  Measurement measurement;
  measurement.determined = true;
  measurement.rows = own.run_count;
  measurement.value = own.quality;
  std::string baselines;
  for (const Expression& x : spec.baselines) {
    const CollapseQuality other = quality(x);
    if (!other.determined)
      return undetermined("Q of " + x.text() + " not determined: " + other.reason, used.size());
    measurement.baselines.emplace_back(x.text(), other.quality);
    baselines += fmt::format("; Q({}) = {}", x.text(), format_value(other.quality));
  }
  measurement.details = fmt::format("Q({}) = {}{} over {} runs in {} group(s) of {}",
                                    spec.variable.text(), format_value(own.quality), baselines,
                                    own.run_count, own.group_count, fmt::join(spec.group_by, ", "));
  return measurement;
}

Measurement paired(const Claim& claim, const Rows& rows, const std::vector<NamedTable>& tables) {
  const StatisticSpec& spec = claim.statistic;
  const Rows references = select_rows(tables, narrowed(claim.selection, *spec.against));
  std::vector<double> relative;
  double largest_in_errors = 0.0;
  std::string largest_at;
  for (const RunRow* row : rows) {
    const auto match =
        std::find_if(references.begin(), references.end(), [&](const RunRow* candidate) {
          return candidate != row &&
                 std::all_of(spec.match.begin(), spec.match.end(), [&](const std::string& column) {
                   return column == "id"
                              ? candidate->text("id") == row->text("id")
                              : same_value(candidate->number(column), row->number(column));
                 });
        });
    if (match == references.end()) continue;
    const double a = spec.of.evaluate(*row), b = spec.of.evaluate(**match);
    if (!std::isfinite(a) || !std::isfinite(b) || b == 0) continue;
    const double difference = (a - b) / b;
    relative.push_back(difference);
    const double errors =
        std::abs(a - b) / std::hypot(error_of(spec.of, *row), error_of(spec.of, **match));
    if (std::isfinite(errors) && errors > largest_in_errors) {
      largest_in_errors = errors;
      largest_at = run_text(*row);
    }
  }
  if (relative.empty())
    return undetermined(fmt::format("no selected run has a reference run ({}) matching on {}",
                                    spec.against->description(), fmt::join(spec.match, ", ")),
                        0);
  Measurement measurement;
  measurement.determined = true;
  measurement.rows = relative.size();
  const auto [low, high] = std::minmax_element(relative.begin(), relative.end());
  if (spec.summary_range) {
    measurement.interval = {*low, *high};
  } else {
    measurement.value = std::max(std::abs(*low), std::abs(*high));
  }
  measurement.details = fmt::format(
      "relative difference of {} against {} over {} matched runs: {} ... {}; largest in "
      "combined errors {} ({})",
      spec.of.text(), spec.against->description(), relative.size(), format_value(*low),
      format_value(*high), format_value(largest_in_errors),
      largest_at.empty() ? "no errors" : largest_at);
  return measurement;
}

Measurement threshold(const StatisticSpec& spec, const Rows& rows) {
  double inside_max = -INFINITY, outside_min = INFINITY;
  std::size_t inside = 0, outside = 0;
  for (const RunRow* row : rows) {
    const double value = spec.of.evaluate(*row);
    if (!std::isfinite(value)) continue;
    if (row->number(spec.class_column) != 0) {
      inside_max = std::max(inside_max, value);
      ++inside;
    } else {
      outside_min = std::min(outside_min, value);
      ++outside;
    }
  }
  if (inside == 0 || outside == 0)
    return undetermined(fmt::format("{} runs with {} = 1 and {} with 0: a threshold needs both",
                                    inside, spec.class_column, outside),
                        inside + outside);
  Measurement measurement;
  measurement.determined = true;
  measurement.rows = inside + outside;
  measurement.interval = {inside_max, outside_min};
  measurement.details = fmt::format(
      "{}: largest with {} = 1 ({} runs) {}, smallest with {} = 0 ({} runs) {}{}", spec.of.text(),
      spec.class_column, inside, format_value(inside_max), spec.class_column, outside,
      format_value(outside_min), inside_max > outside_min ? " (the classes overlap)" : "");
  return measurement;
}

}  // namespace

std::optional<std::string> unmet_requirement(const Claim& claim,
                                             const std::vector<NamedTable>& tables) {
  const Rows rows = select_rows(tables, claim.selection);
  if (static_cast<int>(rows.size()) < claim.requirements.rows)
    return fmt::format("{} runs selected: the claim needs >= {}", rows.size(),
                       claim.requirements.rows);
  for (const auto& [column, count] : claim.requirements.distinct) {
    std::set<std::string> values;
    for (const RunRow* row : rows)
      values.insert(column == "size" ? row->size() : row->text(column));
    if (static_cast<int>(values.size()) < count) {
      std::string list;
      for (const std::string& value : values) list += (list.empty() ? "" : ", ") + value;
      return fmt::format("{} {} value(s){}{}: the claim needs >= {}", values.size(), column,
                         values.empty() ? "" : " ", list, count);
    }
  }
  return std::nullopt;
}

Measurement evaluate_statistic(const Claim& claim, const std::vector<NamedTable>& tables) {
  const StatisticSpec& spec = claim.statistic;
  const Rows rows = select_rows(tables, claim.selection);
  switch (spec.kind) {
    case StatisticKind::value:
      return value_at_cell(spec.of, rows, "the selection");
    case StatisticKind::ratio:
      return ratio(claim, tables);
    case StatisticKind::range:
      return range(spec.of, rows);
    case StatisticKind::fit:
      return spec.model == FitModel::empirical ? fit_law(spec, rows) : fit_line(spec, rows);
    case StatisticKind::collapse:
      return collapse(spec, rows);
    case StatisticKind::paired:
      return paired(claim, rows, tables);
    case StatisticKind::threshold:
      return threshold(spec, rows);
  }
  throw std::logic_error("unknown statistic");
}

}  // namespace orowan::reduce::claims
