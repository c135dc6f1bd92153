// docs/campaigns.md shows every key of the campaign key tables (engine/campaign/campaign_keys.hpp)
// in its example campaign: a key added to a table without a line in the doc fails here.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "engine/campaign/campaign_keys.hpp"

namespace orowan::engine {
namespace {

// The ```yaml block of the doc's "Format" section (the example campaign).
std::string example_campaign() {
  std::ifstream file(OROWAN_CAMPAIGNS_DOC);
  std::stringstream text;
  text << file.rdbuf();
  const std::string doc = text.str();
  const std::size_t start = doc.find("```yaml\nname:");
  if (start == std::string::npos) return "";
  return doc.substr(start, doc.find("```\n", start + 7) - start);
}

// A line "  <key>: ..." at some indentation.
bool shows_key(const std::string& example, std::string_view key) {
  std::istringstream lines(example);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t first = line.find_first_not_of(' ');
    if (first != std::string::npos &&
        line.compare(first, key.size() + 1, std::string(key) + ":") == 0)
      return true;
  }
  return false;
}

TEST(CampaignKeysDoc, TheExampleCampaignShowsEveryKey) {
  const std::string example = example_campaign();
  ASSERT_FALSE(example.empty()) << OROWAN_CAMPAIGNS_DOC << " has no example campaign";
  const auto check = [&](const auto& table) {
    for_each_key(table, [&](const auto& key) {
      EXPECT_TRUE(shows_key(example, key.name)) << key.name << " is not in docs/campaigns.md";
    });
  };
  check(material_keys);
  check(protocol_keys);
  check(adaptive_stop_keys);
  check(grid_lists);
  EXPECT_FALSE(shows_key(example, "no_such_key"));
}

}  // namespace
}  // namespace orowan::engine
