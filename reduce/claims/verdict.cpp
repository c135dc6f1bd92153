#include "reduce/claims/verdict.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace orowan::reduce::claims {

const char* verdict_name(VerdictKind kind) {
  switch (kind) {
    case VerdictKind::holds:
      return "holds";
    case VerdictKind::differs:
      return "differs";
    case VerdictKind::untested:
      return "untested";
  }
  return "?";
}

namespace {

Verdict verdict(VerdictKind kind, std::string reason) {
  Verdict result;
  result.kind = kind;
  result.reason = std::move(reason);
  return result;
}

Verdict against_value(const Expectation& study, const Measurement& m) {
  const bool rule_in_errors = study.tolerance_errors || !study.tolerance_relative;
  const double k = study.tolerance_errors.value_or(study.tolerance_relative ? 0.0 : 2.0);
  const double difference = m.value - study.value;
  Verdict result;
  result.deviation_errors = std::isfinite(m.error) && m.error > 0 ? difference / m.error : NAN;
  result.deviation_percent = study.value != 0 ? 100.0 * difference / study.value : NAN;
  const bool within_errors =
      rule_in_errors && std::isfinite(m.error) && std::abs(difference) <= k * m.error;
  const bool within_relative =
      study.tolerance_relative &&
      std::abs(difference) <= *study.tolerance_relative * std::abs(study.value);
  if (!std::isfinite(m.error) && !study.tolerance_relative)
    return verdict(VerdictKind::untested, "the rule is in errors and the measurement has none");
  std::string rule;
  if (rule_in_errors) rule = fmt::format("{:g} errors", k);
  if (study.tolerance_relative)
    rule += fmt::format("{}{:g}%", rule.empty() ? "" : " or ", 100 * *study.tolerance_relative);
  const std::string by = std::isfinite(result.deviation_errors)
                             ? fmt::format("{:+.3g}%, {:+.3g} errors", result.deviation_percent,
                                           result.deviation_errors)
                             : fmt::format("{:+.3g}%", result.deviation_percent);
  result.kind = within_errors || within_relative ? VerdictKind::holds : VerdictKind::differs;
  result.reason =
      fmt::format("{}: {} {}", by, result.kind == VerdictKind::holds ? "within" : "outside", rule);
  return result;
}

Verdict against_bounds(const Expectation& study, const Measurement& m) {
  const double k = study.tolerance_errors.value_or(0.0);
  const double r = study.tolerance_relative.value_or(0.0);
  const double error = std::isfinite(m.error) ? m.error : 0.0;
  const double low = m.interval ? m.interval->first : m.value;
  const double high = m.interval ? m.interval->second : m.value;
  const bool has_low = study.kind != ExpectationKind::below;
  const bool has_high = study.kind != ExpectationKind::above;
  const double bound_low = study.kind == ExpectationKind::range ? study.low : study.value;
  const double bound_high = study.kind == ExpectationKind::range ? study.high : study.value;
  const double allowed_low = bound_low - std::abs(bound_low) * r - (m.interval ? 0.0 : k * error);
  const double allowed_high =
      bound_high + std::abs(bound_high) * r + (m.interval ? 0.0 : k * error);
  std::string allowance;
  if (k > 0 && !m.interval) allowance += fmt::format("{:g} errors", k);
  if (r > 0) allowance += fmt::format("{}{:g}%", allowance.empty() ? "" : " and ", 100 * r);
  const std::string with = allowance.empty() ? "" : " (allowing " + allowance + ")";
  // How far outside: in percent of the bound, or as a difference when the bound is 0.
  const auto outside = [&](double measured, double bound, const char* side) {
    Verdict result;
    result.kind = VerdictKind::differs;
    const std::string by =
        bound != 0 ? fmt::format("{:.3g}%", 100 * std::abs(measured - bound) / std::abs(bound))
                   : format_value(std::abs(measured - bound));
    result.reason =
        fmt::format("{} is {} {:g}{} by {}", format_value(measured), side, bound, with, by);
    if (bound != 0) result.deviation_percent = 100 * (measured - bound) / std::abs(bound);
    if (error > 0 && !m.interval) result.deviation_errors = (measured - bound) / error;
    return result;
  };
  if (has_low && low < allowed_low) return outside(low, bound_low, "below");
  if (has_high && high > allowed_high) return outside(high, bound_high, "above");
  return verdict(VerdictKind::holds, fmt::format("inside {}{}", study.text, with));
}

Verdict containing(const Expectation& study, const Measurement& m) {
  const double r = study.tolerance_relative.value_or(0.0);
  const double low = m.interval->first, high = m.interval->second;
  const double widen = r * std::max(std::abs(low), std::abs(high));
  if (study.value >= low - widen && study.value <= high + widen)
    return verdict(VerdictKind::holds,
                   fmt::format("{:g} lies in the measured {} ... {}", study.value,
                               format_value(low), format_value(high)));
  return verdict(VerdictKind::differs,
                 fmt::format("{:g} lies outside the measured {} ... {}", study.value,
                             format_value(low), format_value(high)));
}

Verdict against_baselines(const Measurement& m) {
  std::vector<std::string> worse, better;
  for (const auto& [name, quality] : m.baselines)
    (m.value < quality ? better : worse)
        .push_back(fmt::format("Q({}) = {}", name, format_value(quality)));
  if (worse.empty())
    return verdict(VerdictKind::holds,
                   fmt::format("Q {} is below {}", format_value(m.value), fmt::join(better, ", ")));
  return verdict(VerdictKind::differs, fmt::format("Q {} is not below {}", format_value(m.value),
                                                   fmt::join(worse, ", ")));
}

}  // namespace

Verdict judge(const Expectation& study, const Measurement& measurement) {
  if (!measurement.determined) return verdict(VerdictKind::untested, measurement.reason);
  switch (study.kind) {
    case ExpectationKind::value:
      if (measurement.interval)
        return verdict(VerdictKind::untested, "a range is compared with `range`, not `value`");
      return against_value(study, measurement);
    case ExpectationKind::range:
    case ExpectationKind::below:
    case ExpectationKind::above:
      return against_bounds(study, measurement);
    case ExpectationKind::inside:
      if (!measurement.interval)
        return verdict(VerdictKind::untested, "`inside` compares with a measured interval");
      return containing(study, measurement);
    case ExpectationKind::better_than_baselines:
      return against_baselines(measurement);
    case ExpectationKind::within_claim:
      return verdict(VerdictKind::untested, "the claim referred to was not resolved");
  }
  return verdict(VerdictKind::untested, "unknown rule");
}

}  // namespace orowan::reduce::claims
