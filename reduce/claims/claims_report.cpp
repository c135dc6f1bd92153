#include "reduce/claims/claims_report.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>

#include "reduce/claims/statistic.hpp"

namespace orowan::reduce::claims {

namespace {

// A `within_claim` rule becomes the range that the earlier claim measured.
Expectation resolved(const Claim& claim, const std::vector<ClaimResult>& earlier) {
  Expectation study = claim.study;
  if (study.kind != ExpectationKind::within_claim) return study;
  for (const ClaimResult& result : earlier) {
    if (result.claim->id != study.claim) continue;
    const Measurement& reference = result.measurement;
    if (!reference.determined) return study;  // judged untested below
    study.kind = ExpectationKind::range;
    study.low = reference.interval ? reference.interval->first : reference.value;
    study.high = reference.interval ? reference.interval->second : reference.value;
    study.text = fmt::format("{} ... {} (claim {})", format_value(study.low),
                             format_value(study.high), study.claim);
  }
  return study;
}

}  // namespace

std::vector<ClaimResult> evaluate_claims(const std::vector<Claim>& claims,
                                         const std::vector<NamedTable>& tables) {
  std::vector<ClaimResult> results;
  for (const Claim& claim : claims) {
    ClaimResult result;
    result.claim = &claim;
    const Expectation study = resolved(claim, results);
    result.study_text = study.text;
    if (const std::optional<std::string> unmet = unmet_requirement(claim, tables)) {
      result.measurement.reason = *unmet;
      result.verdict = {VerdictKind::untested, *unmet};
    } else {
      try {
        result.measurement = evaluate_statistic(claim, tables);
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(
            fmt::format("{}: claim '{}': {}", claim.location, claim.id, error.what()));
      }
      result.verdict =
          study.kind == ExpectationKind::within_claim
              ? Verdict{VerdictKind::untested,
                        fmt::format("claim {} is untested: it gives no reference range",
                                    study.claim)}
              : judge(study, result.measurement);
    }
    results.push_back(std::move(result));
  }
  return results;
}

namespace {

// A Markdown table cell: no line breaks, '|' escaped.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\')
      out += '\\', out += c;
    else if (c == '\n')
      out += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20)
      out += fmt::format("\\u{:04x}", c);
    else
      out += c;
  }
  return out + "\"";
}

std::string json_number(double value) {
  return std::isfinite(value) ? fmt::format("{:.17g}", value) : "null";
}

std::string number_field(double value) {
  return std::isfinite(value) ? fmt::format("{:.6g}", value) : "";
}

}  // namespace

void write_markdown(std::ostream& out, const std::vector<ClaimResult>& results) {
  out << "| claim | study | measured | runs | verdict | reason |\n";
  out << "|---|---|---|---|---|---|\n";
  for (const ClaimResult& r : results)
    fmt::print(out, "| **{}**: {} | {} | {} | {} | **{}** | {} |\n", r.claim->id,
               cell(r.claim->statement), cell(r.study_text), cell(r.measurement.text()),
               r.measurement.rows, verdict_name(r.verdict.kind), cell(r.verdict.reason));
  out << "\n";
  for (const ClaimResult& r : results)
    fmt::print(out, "- **{}** — runs: {}{}{}\n", r.claim->id, r.claim->selection.description(),
               r.measurement.details.empty() ? "" : "; ", r.measurement.details);
}

void write_csv(std::ostream& out, const std::vector<ClaimResult>& results) {
  out << "id,statement,study,measured,value,error,low,high,runs,verdict,deviation_errors,"
         "deviation_percent,reason,selection,details\n";
  for (const ClaimResult& r : results) {
    const auto& interval = r.measurement.interval;
    fmt::print(out, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(r.claim->id),
               csv_field(r.claim->statement), csv_field(r.study_text),
               csv_field(r.measurement.text()), number_field(r.measurement.value),
               number_field(r.measurement.error), interval ? number_field(interval->first) : "",
               interval ? number_field(interval->second) : "", r.measurement.rows,
               verdict_name(r.verdict.kind), number_field(r.verdict.deviation_errors),
               number_field(r.verdict.deviation_percent), csv_field(r.verdict.reason),
               csv_field(r.claim->selection.description()), csv_field(r.measurement.details));
  }
}

void write_json(std::ostream& out, const std::vector<ClaimResult>& results) {
  out << "[\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ClaimResult& r = results[i];
    const auto& interval = r.measurement.interval;
    fmt::print(out,
               "  {{\"id\": {}, \"statement\": {}, \"study\": {}, \"measured\": {}, \"value\": {}, "
               "\"error\": {}, \"low\": {}, \"high\": {}, \"runs\": {}, \"verdict\": {}, "
               "\"deviation_errors\": {}, \"deviation_percent\": {}, \"reason\": {}, "
               "\"selection\": {}, \"details\": {}}}{}\n",
               json_string(r.claim->id), json_string(r.claim->statement), json_string(r.study_text),
               json_string(r.measurement.text()), json_number(r.measurement.value),
               json_number(r.measurement.error), json_number(interval ? interval->first : NAN),
               json_number(interval ? interval->second : NAN), r.measurement.rows,
               json_string(verdict_name(r.verdict.kind)), json_number(r.verdict.deviation_errors),
               json_number(r.verdict.deviation_percent), json_string(r.verdict.reason),
               json_string(r.claim->selection.description()), json_string(r.measurement.details),
               i + 1 < results.size() ? "," : "");
  }
  out << "]\n";
}

}  // namespace orowan::reduce::claims
