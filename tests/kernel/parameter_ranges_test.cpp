// The parameter table (kernel/parameter_ranges.hpp): its bounds are the ones the kernel
// enforces, its interval texts are what docs/campaigns.md says, and the ends of open intervals
// are refused (the command line once accepted alpha = 0 and 0.5, which the kernel refuses).

#include "kernel/parameter_ranges.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "kernel/scene.hpp"

namespace {

using namespace orowan::kernel;

TEST(ParameterRanges, IntervalTextsAreTheDocumentedOnes) {
  EXPECT_EQ(parameter::alpha.interval(), "in (0, 0.5)");
  EXPECT_EQ(parameter::restitution.interval(), "in (0, 1]");
  EXPECT_EQ(parameter::poisson_ratio.interval(), "in (-1, 0.5)");
  EXPECT_EQ(parameter::friction.interval(), ">= 0");
  EXPECT_EQ(parameter::density.expectation(), "must be > 0 [kg/m^3]");
  EXPECT_EQ(parameter::cells_x.interval(), ">= 4");
}

TEST(ParameterRanges, OpenEndsAreRefusedClosedEndsAccepted) {
  EXPECT_FALSE(parameter::alpha.contains(0.0));
  EXPECT_FALSE(parameter::alpha.contains(0.5));
  EXPECT_TRUE(parameter::alpha.contains(0.25));
  EXPECT_FALSE(parameter::restitution.contains(0.0));
  EXPECT_TRUE(parameter::restitution.contains(1.0));
  EXPECT_TRUE(parameter::friction.contains(0.0));
  EXPECT_FALSE(parameter::friction.contains(-1e-300));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const ParameterRange* range : parameter::all) {
    EXPECT_FALSE(range->contains(nan)) << range->key;
    EXPECT_FALSE(range->contains(inf)) << range->key;
  }
}

// kernel::validate refuses exactly what the table refuses, with the table's message.
TEST(ParameterRanges, ValidateEnforcesTheTable) {
  for (const double alpha : {0.0, 0.5, -0.1, 0.7}) {
    Scene scene;
    scene.shape.alpha = alpha;
    try {
      validate(scene, /*allow_unstable_time_step=*/true);
      ADD_FAILURE() << "alpha " << alpha << " accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("must be in (0, 0.5)"), std::string::npos)
          << error.what();
    }
  }
  Scene scene;
  scene.shape.alpha = 0.25;
  EXPECT_NO_THROW(validate(scene, /*allow_unstable_time_step=*/true));
  EXPECT_THROW(validate(ShearSettings{.shear_rate = 1.0, .friction = -0.1}), std::invalid_argument);
  EXPECT_NO_THROW(validate(ShearSettings{.shear_rate = 0.0, .friction = 0.0}));
}

// docs/campaigns.md annotates each key of its example campaign with the range: the same text.
TEST(ParameterRanges, CampaignDocumentationQuotesTheTable) {
  std::ifstream file(OROWAN_CAMPAIGNS_DOC);
  ASSERT_TRUE(file) << OROWAN_CAMPAIGNS_DOC;
  std::stringstream text;
  text << file.rdbuf();
  const std::string doc = text.str();
  for (const ParameterRange* range :
       {&parameter::density, &parameter::diameter, &parameter::youngs_modulus,
        &parameter::poisson_ratio, &parameter::alpha, &parameter::restitution, &parameter::friction,
        &parameter::shear_rate, &parameter::time_step}) {
    const std::size_t line_start = doc.find(std::string(range->key) + ":");
    ASSERT_NE(line_start, std::string::npos) << range->key << " not in the doc";
    const std::size_t line_end = doc.find('\n', line_start);
    const std::string line = doc.substr(line_start, line_end - line_start);
    EXPECT_NE(line.find(range->interval()), std::string::npos)
        << "docs/campaigns.md: '" << line << "' does not say " << range->interval();
  }
}

}  // namespace
