// Every kind of bad campaign input gives one CampaignError whose message starts with
// "<file>:<line>:<column>: <key>: " pointing at the offending text, and says what is expected.
// Line and column are computed here from the test's own text (campaign_text.hpp), not taken
// from the parser's output.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "campaign_text.hpp"
#include "kernel/stability.hpp"

namespace orowan::engine {
namespace {

using testing::error_of;
using testing::parse;
using testing::valid_lines;
using testing::with_line;

// Replaces line `line` by `replacement` and expects an error located at the first occurrence
// of `token` in that line, naming `key` and containing `expected`.
void expect_error_at(int line, const std::string& replacement, const std::string& token,
                     const std::string& key, const std::string& expected) {
  const std::size_t column = replacement.find(token);
  ASSERT_NE(column, std::string::npos) << token;
  const std::string message = error_of(with_line(line, replacement));
  const std::string prefix = fmt::format("test.yaml:{}:{}: {}: ", line, column + 1, key);
  EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
  EXPECT_NE(message.find(expected), std::string::npos) << message;
}

TEST(CampaignValidation, ValidTextParses) {
  const Campaign campaign = parse(testing::join(valid_lines()));
  EXPECT_EQ(campaign.name, "test");
  EXPECT_EQ(campaign.store, "test.h5");
  EXPECT_EQ(campaign.source_path, "test.yaml");
  EXPECT_DOUBLE_EQ(campaign.material.youngs_modulus, 1.0e6);
  EXPECT_DOUBLE_EQ(campaign.time_step.max, 8.9e-6);
  EXPECT_EQ(campaign.protocol.shear_steps, 2000);
  EXPECT_EQ(campaign.protocol.checkpoint_interval, 500);
  ASSERT_EQ(campaign.grids[0].sizes.size(), 2u);
  EXPECT_EQ(campaign.grids[0].sizes[1], (std::array<int, 2>{24, 8}));
  EXPECT_EQ(campaign.grids[0].friction, (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(campaign.source_text, testing::join(valid_lines()));
}

TEST(CampaignValidation, UnknownKey) {
  expect_error_at(4, "  densty: 1000", "densty", "material.densty",
                  "unknown key: expected one of density, diameter, youngs_modulus, poisson_ratio");
  expect_error_at(1, "nmae: test", "nmae", "nmae", "unknown key");
}

TEST(CampaignValidation, DuplicateKey) {
  expect_error_at(2, "name: again", "name", "name", "duplicate key");
}

TEST(CampaignValidation, MissingKeyPointsAtItsMap) {
  // Line 8 (time_step) replaced by a comment: the root map (line 1, column 1) lacks it.
  const std::string message = error_of(with_line(8, "# no time step"));
  EXPECT_EQ(message.rfind("test.yaml:1:1: time_step: missing: expected", 0), 0u) << message;
  // A nested map's mark is its first key.
  const std::string nested = error_of(with_line(5, "  # no diameter"));
  EXPECT_EQ(nested.rfind("test.yaml:4:3: material.diameter: missing", 0), 0u) << nested;
}

TEST(CampaignValidation, WrongTypes) {
  expect_error_at(16, "  alpha: [0.05, abc]", "abc", "grid.alpha[1]", "expected a number");
  expect_error_at(16, "  alpha: [\"0.05\"]", "\"0.05\"", "grid.alpha[0]",
                  "expected a number, got a quoted string");
  expect_error_at(16, "  alpha: 0.05", "0.05", "grid.alpha", "expected a list of numbers");
  expect_error_at(10, "  relaxation_steps: 1000.5", "1000.5", "protocol.relaxation_steps",
                  "expected a whole number");
  expect_error_at(15, "  sizes: [[20]]", "[20]", "grid.sizes[0]", "expected [N_x, N_y]");
  expect_error_at(19, "  restitution: {e: 0.4}", "{e: 0.4}", "grid.restitution",
                  "expected a list of numbers, got a map");
  expect_error_at(4, "  density: .nan", ".nan", "material.density", "expected a number");
}

TEST(CampaignValidation, ScalarWhereAMapBelongs) {
  std::vector<std::string> lines = valid_lines();
  lines.erase(lines.begin() + 9, lines.begin() + 13);  // the protocol's four entries
  lines[8] = "protocol: 5";
  const std::string message = error_of(testing::join(lines));
  EXPECT_EQ(message.rfind("test.yaml:9:11: protocol: 5: expected a map with the keys", 0), 0u)
      << message;
}

TEST(CampaignValidation, EmptyList) {
  expect_error_at(18, "  friction: []", "[]", "grid.friction", "expected a non-empty list");
  expect_error_at(15, "  sizes: []", "[]", "grid.sizes", "expected a non-empty list");
}

TEST(CampaignValidation, RepeatedGridValue) {
  expect_error_at(16, "  alpha: [0.05, 0.050]", "0.050", "grid.alpha[1]", "repeats grid.alpha[0]");
  expect_error_at(15, "  sizes: [[20, 8], [20, 8]]", "[20, 8]]", "grid.sizes[1]",
                  "repeats grid.sizes[0]");
}

// The kernel's ranges (kernel/scene.cpp), reported with the campaign's key and position.
TEST(CampaignValidation, ValuesOutsideTheirPhysicalRange) {
  expect_error_at(16, "  alpha: [0.05, 0.7]", "0.7", "grid.alpha[1]", "must be in (0, 0.5)");
  expect_error_at(15, "  sizes: [[20, 9]]", "9", "grid.sizes[0].N_y", "must be even");
  expect_error_at(15, "  sizes: [[2, 8]]", "2", "grid.sizes[0].N_x", "must be >= 4");
  expect_error_at(18, "  friction: [0, -0.1]", "-0.1", "grid.friction[1]", "must be >= 0");
  expect_error_at(17, "  shear_rate: [-1]", "-1", "grid.shear_rate[0]", "must be >= 0");
  expect_error_at(19, "  restitution: [0]", "0", "grid.restitution[0]", "must be in (0, 1]");
  expect_error_at(7, "  poisson_ratio: 0.5", "0.5", "material.poisson_ratio",
                  "must be in (-1, 0.5)");
  expect_error_at(4, "  density: -1000", "-1000", "material.density", "must be > 0");
  expect_error_at(8, "time_step: 0", "0", "time_step", "must be > 0");
  expect_error_at(11, "  shear_steps: 0", "0", "protocol.shear_steps", "must be >= 1");
  expect_error_at(13, "  checkpoint_interval: -5", "-5", "protocol.checkpoint_interval",
                  "must be >= 1");
  expect_error_at(1, "name: my campaign", "my campaign", "name", "letters, digits");
}

TEST(CampaignValidation, RecordIntervalWithinTheShearRun) {
  expect_error_at(12, "  record_interval: 5000", "5000", "protocol.record_interval",
                  "must be in [1, protocol.shear_steps = 2000]");
  expect_error_at(12, "  record_interval: 0", "0", "protocol.record_interval", "must be in [1");
}

// The bound of kernel/stability.hpp falls with alpha, so the grid's largest alpha decides.
TEST(CampaignValidation, TimeStepAboveTheStabilityBoundOfTheLargestAlpha) {
  const kernel::Material material;  // the material of valid_lines()
  const double bound_05 = kernel::max_stable_time_step(material, 0.05);
  const double bound_07 = kernel::max_stable_time_step(material, 0.07);
  ASSERT_LT(bound_07, bound_05);
  const std::string between = fmt::format("{:.6g}", 0.5 * (bound_05 + bound_07));
  expect_error_at(8, "time_step: " + between, between, "time_step",
                  "stability bound at the grid's largest alpha 0.07");
  // The same time step passes when 0.05 is the largest alpha.
  std::vector<std::string> lines = valid_lines();
  lines[7] = "time_step: " + between;
  lines[15] = "  alpha: [0.05]";
  EXPECT_NO_THROW(parse(testing::join(lines)));
}

TEST(CampaignValidation, YamlSyntaxError) {
  const std::string message = error_of(with_line(16, "  alpha: [0.05, 0.07"));
  EXPECT_EQ(message.rfind("test.yaml:", 0), 0u) << message;
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
}

TEST(CampaignValidation, EmptyDocument) {
  const std::string message = error_of("# nothing\n");
  EXPECT_EQ(message.rfind("test.yaml", 0), 0u) << message;
  EXPECT_NE(message.find("expected a map with the keys name, store"), std::string::npos) << message;
}

TEST(CampaignValidation, UnreadableFileNamesThePath) {
  try {
    load_campaign("/nonexistent/campaign.yaml");
    FAIL() << "no error";
  } catch (const CampaignError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/campaign.yaml"), std::string::npos);
  }
}

TEST(CampaignValidation, WholeNumbersMayBeWrittenInExponentForm) {
  const Campaign campaign = parse(with_line(10, "  relaxation_steps: 1e6"));
  EXPECT_EQ(campaign.protocol.relaxation_steps, 1000000);
}

}  // namespace
}  // namespace orowan::engine
