// The claims tool (reduce/claims/) on constructed tables whose answers are known in closed
// form: a line's slope, an exact collapse, a separating threshold, a paired difference; and its
// refusals (malformed CSV, bad claims files) with the location they name.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "reduce/claims/claims_file.hpp"
#include "reduce/claims/claims_report.hpp"
#include "reduce/claims/csv_table.hpp"
#include "reduce/claims/expression.hpp"
#include "reduce/claims/run_table.hpp"

namespace orowan::reduce::claims {
namespace {

struct TableRun {
  std::string id;
  int nx = 100, ny = 40;
  double alpha = 0.05, shear_rate = 0.1, friction = 0.0, restitution = 0.4;
  double mu_b = 1e-3, mu_b_error = 1e-6, inertial_number = 1e-5, v_d_over_v_s = 0.02;
  double scaled_deficit = 0.2, window = 0.2;
  int single = 1, valid = 1;
};

std::string write_table(const std::string& name, const std::vector<TableRun>& runs) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream out(path);
  out.precision(17);
  out << "id,N_x,N_y,alpha,shear_rate,friction,restitution,kappa,mu_b,mu_b_error,"
         "inertial_number,v_d_over_v_s,scaled_deficit,measured_single_dislocation,"
         "numerically_valid,validity_reason,window_fraction\n";
  for (const TableRun& r : runs)
    out << r.id << ',' << r.nx << ',' << r.ny << ',' << r.alpha << ',' << r.shear_rate << ','
        << r.friction << ',' << r.restitution << ",0.44," << r.mu_b << ',' << r.mu_b_error << ','
        << r.inertial_number << ',' << r.v_d_over_v_s << ',' << r.scaled_deficit << ',' << r.single
        << ',' << r.valid << ",\"a reason, with a comma\"," << r.window << '\n';
  return path;
}

std::vector<ClaimResult> evaluate(const std::string& claims_yaml, const std::vector<TableRun>& runs,
                                  std::vector<Claim>& claims, std::vector<NamedTable>& tables) {
  claims = parse_claims(claims_yaml, "test.claims.yaml");
  tables = {load_table("t=" + write_table("claims_test.csv", runs))};
  return evaluate_claims(claims, tables);
}

TEST(ClaimsCsv, QuotedCommasStayInTheirFieldAndAShiftedRowIsRefusedWithItsLine) {
  EXPECT_EQ(split_csv_record("a,\"b, c\",\"d \"\"e\"\"\""),
            (std::vector<std::string>{"a", "b, c", "d \"e\""}));
  const std::string path = (std::filesystem::temp_directory_path() / "shifted.csv").string();
  std::ofstream(path) << "id,reason,mu_b\nx,fine,1\ny,unquoted, comma,2\n";
  try {
    read_csv(path);
    FAIL() << "a row with 4 fields under a 3-field header was read";
  } catch (const CsvError& error) {
    EXPECT_NE(std::string(error.what()).find("shifted.csv:3: 4 fields, expected 3"),
              std::string::npos)
        << error.what();
  }
}

TEST(ClaimsExpression, ProductsAndRatiosOfPowersOfColumns) {
  std::vector<TableRun> runs(1);
  runs[0].id = "a";
  runs[0].friction = 0.1;
  const NamedTable table = load_table(write_table("expression.csv", runs));
  const RunRow& row = table.rows.at(0);
  EXPECT_DOUBLE_EQ(Expression::parse("kappa * alpha^0.5 * v_d_over_v_s").evaluate(row),
                   0.44 * std::sqrt(0.05) * 0.02);
  EXPECT_DOUBLE_EQ(Expression::parse("mu_b / friction").evaluate(row), 1e-3 / 0.1);
  EXPECT_DOUBLE_EQ(Expression::parse("2 * mu_b").evaluate(row), 2e-3);
  EXPECT_THROW(Expression::parse("kappa ^"), std::invalid_argument);
  EXPECT_THROW(Expression::parse("kappa + alpha"), std::invalid_argument);
}

// mu_b = 1e-3 + 2.8 mu_p exactly: the fitted slope is 2.8 to round-off; the claim holds against
// 2.8 and differs from 2.0 by +40%.
TEST(ClaimsFit, ALinearLawIsRecoveredAndJudgedByItsRule) {
  std::vector<TableRun> runs;
  for (const double friction : {0.0, 1e-3, 1e-2, 0.1}) {
    TableRun r;
    r.id = "f" + std::to_string(runs.size());
    r.friction = friction;
    r.mu_b = 1e-3 + 2.8 * friction + (runs.size() % 2 ? 1e-9 : -1e-9);
    runs.push_back(r);
  }
  const std::string yaml = R"(claims:
  - id: slope
    statement: "c = 2.8"
    statistic: {kind: fit, model: linear, x: friction, parameter: slope}
    study: {value: 2.8, tolerance: {relative: 0.01}}
  - id: wrong
    statement: "c = 2.0"
    statistic: {kind: fit, model: linear, x: friction, parameter: slope}
    study: {value: 2.0, tolerance: {relative: 0.15}}
  - id: two-points
    statement: "c from two runs"
    select: {friction: {max: 1.0e-3}}
    statistic: {kind: fit, model: linear, x: friction, parameter: slope}
    study: {value: 2.8}
)";
  std::vector<Claim> claims;
  std::vector<NamedTable> tables;
  const auto results = evaluate(yaml, runs, claims, tables);
  EXPECT_NEAR(results[0].measurement.value, 2.8, 1e-5);
  EXPECT_EQ(results[0].verdict.kind, VerdictKind::holds);
  EXPECT_EQ(results[1].verdict.kind, VerdictKind::differs);
  EXPECT_NEAR(results[1].verdict.deviation_percent, 40.0, 1e-3);
  EXPECT_EQ(results[2].verdict.kind, VerdictKind::untested);
  EXPECT_NE(results[2].verdict.reason.find("2 point(s) for a 2-parameter fit"), std::string::npos);
}

// mu_b is an exact function of v_d/v_s over two sizes while I is scrambled: Q(v_d/v_s) = 0 to
// round-off, below Q(I); on one size the same claim is untested and says why.
TEST(ClaimsCollapse, AnExactMasterCurveBeatsAScrambledBaselineAndOneSizeIsUntested) {
  std::vector<TableRun> runs;
  const double scramble[] = {3.0, 0.2, 7.0, 1.1, 0.4, 9.0, 2.2, 0.6};
  for (int i = 0; i < 8; ++i) {
    TableRun r;
    r.id = "c" + std::to_string(i);
    r.nx = i % 2 ? 400 : 100;
    r.v_d_over_v_s = 0.01 * (i + 1);
    r.mu_b = 1e-3 * std::pow(r.v_d_over_v_s / 0.01, 1.5);
    r.inertial_number = 1e-5 * scramble[i];
    runs.push_back(r);
  }
  const std::string yaml = R"(claims:
  - id: sizes
    statement: "v_d/v_s organises mu_b"
    statistic: {kind: collapse, variable: v_d_over_v_s, baselines: [inertial_number]}
    study: {better_than_baselines: true}
    requires: {distinct: {size: 2}}
  - id: one-size
    statement: "the same at one size"
    select: {N_x: 100}
    statistic: {kind: collapse, variable: v_d_over_v_s, baselines: [inertial_number]}
    study: {better_than_baselines: true}
    requires: {distinct: {size: 2}}
)";
  std::vector<Claim> claims;
  std::vector<NamedTable> tables;
  const auto results = evaluate(yaml, runs, claims, tables);
  EXPECT_LT(results[0].measurement.value, 1e-8);
  ASSERT_EQ(results[0].measurement.baselines.size(), 1u);
  EXPECT_GT(results[0].measurement.baselines[0].second, 0.3);
  EXPECT_EQ(results[0].verdict.kind, VerdictKind::holds);
  EXPECT_EQ(results[1].verdict.kind, VerdictKind::untested);
  EXPECT_NE(results[1].verdict.reason.find("(100,40): the claim needs >= 2"), std::string::npos)
      << results[1].verdict.reason;
}

// Runs with one dislocation up to N(6-Z) alpha^1.5 = 0.40, several from 0.51: 0.5 separates
// them, 0.3 does not. A run reduced with two windows differs by exactly 10%: "below 5%"
// differs. A range of a second group is judged against the first claim's range.
TEST(ClaimsThresholdPairedAndReferences, ClosedFormAnswers) {
  std::vector<TableRun> runs;
  for (const double deficit : {0.2, 0.3, 0.4, 0.51, 0.7}) {
    TableRun r;
    r.id = "d" + std::to_string(runs.size());
    r.scaled_deficit = deficit;
    r.single = deficit < 0.5;
    r.shear_rate = 1.0 + runs.size() / 2;  // 1 ... 5
    runs.push_back(r);
    TableRun wide = r;
    wide.window = 0.5;
    wide.mu_b = r.mu_b / 1.1;  // (0.2 window - 0.5 window) / 0.5 window = +10%
    runs.push_back(wide);
  }
  const std::string yaml = R"(claims:
  - id: threshold
    statement: "one dislocation below 0.5"
    select: {window: 0.2}
    statistic: {kind: threshold, of: scaled_deficit, class: measured_single_dislocation}
    study: {inside: 0.5}
  - id: not-0.3
    statement: "one dislocation below 0.3"
    select: {window: 0.2}
    statistic: {kind: threshold, of: scaled_deficit, class: measured_single_dislocation}
    study: {inside: 0.3}
  - id: window
    statement: "robust to the window"
    select: {window: 0.2}
    statistic: {kind: paired, against: {window: 0.5}}
    study: {below: 0.05}
  - id: deficits-low
    statement: "the low rates' deficits"
    select: {window: 0.2, shear_rate: {max: 3}}
    statistic: {kind: range, of: scaled_deficit}
    study: {range: [0, 1]}
  - id: deficits-high
    statement: "the high rates' deficits lie in the low rates' range"
    select: {window: 0.2, shear_rate: {min: 4}}
    statistic: {kind: range, of: scaled_deficit}
    study: {within_claim: deficits-low}
)";
  std::vector<Claim> claims;
  std::vector<NamedTable> tables;
  const auto results = evaluate(yaml, runs, claims, tables);
  ASSERT_TRUE(results[0].measurement.interval);
  EXPECT_DOUBLE_EQ(results[0].measurement.interval->first, 0.4);
  EXPECT_DOUBLE_EQ(results[0].measurement.interval->second, 0.51);
  EXPECT_EQ(results[0].verdict.kind, VerdictKind::holds);
  EXPECT_EQ(results[1].verdict.kind, VerdictKind::differs);
  EXPECT_NEAR(results[2].measurement.value, 0.1, 1e-12);
  EXPECT_EQ(results[2].measurement.rows, 5u);
  EXPECT_EQ(results[2].verdict.kind, VerdictKind::differs);
  // deficits at rates 4, 5 (0.51, 0.7) against those at 1 ... 3 (0.2 ... 0.4): above by 75%.
  EXPECT_EQ(results[4].verdict.kind, VerdictKind::differs);
  EXPECT_NEAR(results[4].verdict.deviation_percent, 75.0, 1e-9);
}

TEST(ClaimsFile, ErrorsNameTheLineColumnAndKey) {
  const auto message = [](const std::string& yaml) {
    try {
      parse_claims(yaml, "mine.claims.yaml");
    } catch (const ClaimsFileError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("claims:\n  - id: a\n    statement: s\n    statistic: {kind: slope}\n"
                    "    study: {value: 1}\n")
                .find("mine.claims.yaml:4:23: error: claims[0].statistic.kind: 'slope': expected "
                      "one of value, ratio, range, fit, collapse, paired, threshold"),
            std::string::npos);
  EXPECT_NE(message("claims:\n  - id: a\n    statement: s\n    statistic: {kind: value}\n")
                .find("claims[0].study: missing"),
            std::string::npos);
  EXPECT_NE(message("claims:\n  - id: a\n    statement: s\n    statistic: {kind: value}\n"
                    "    study: {value: 1, range: [0, 2]}\n")
                .find("expected exactly one rule"),
            std::string::npos);
  EXPECT_NE(message("claims:\n  - id: a\n    statement: s\n    statistic: {kind: range}\n"
                    "    study: {within_claim: b}\n")
                .find("names no earlier claim"),
            std::string::npos);
}

}  // namespace
}  // namespace orowan::reduce::claims
