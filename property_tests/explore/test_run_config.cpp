// Run config YAML: defaults, overrides, and errors that name file, line and key.

#include <gtest/gtest.h>

#include "harness/explore/run_config.h"

using namespace omnitopo;

// spec: EXPL-5
TEST(RunConfig, overridesAndErrorsWithLines) {
  auto ok = explore::parseRunConfig("explorer:\n  v_max: 1.5\nsensor:\n  d_max: 4.0\n", "c.yaml");
  ASSERT_TRUE(ok.ok()) << ok.error().describe();
  EXPECT_EQ(ok.value().explorer.v_max, 1.5);
  EXPECT_EQ(ok.value().explorer.graph.descriptor.d_max, 4.0);  // follows the sensor
  auto unknown = explore::parseRunConfig("explorer:\n  v_max: 1.5\n  speed: 3\n", "c.yaml");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().where, "c.yaml:3: explorer.speed");
  auto section = explore::parseRunConfig("planner: {}\n", "c.yaml");
  EXPECT_EQ(section.error().where, "c.yaml:1");
  auto type = explore::parseRunConfig("sim:\n  max_sim_time_s: soon\n", "c.yaml");
  EXPECT_EQ(type.error().where, "c.yaml:2: sim.max_sim_time_s");
  auto malformed = explore::parseRunConfig("sim: [1, 2\n", "c.yaml");
  EXPECT_FALSE(malformed.ok());
  auto choice = explore::parseRunConfig("frontier:\n  placement: somewhere\n", "c.yaml");
  EXPECT_NE(choice.error().message.find("clearance"), std::string::npos);
  auto invalid = explore::parseRunConfig("explorer:\n  v_max: -1\n", "c.yaml");
  EXPECT_NE(invalid.error().where.find("explorer.v_max"), std::string::npos);
  EXPECT_FALSE(explore::loadRunConfig("/nonexistent/config.yaml").ok());
}
