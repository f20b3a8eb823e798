// Run config YAML: defaults, overrides, and errors that name file, line and key.

#include <gtest/gtest.h>

#include "app/explore/run_config.h"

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

TEST(RunConfig, localPlannerSectionAndTheVehicleRadiusReachTheLocalPlanner) {
  auto ok = explore::parseRunConfig(
      "vehicle:\n  radius: 0.2\nlocal_planner:\n  grid_size_z: 2.0\n  clearance_hard_m: 0.35\n", "c.yaml");
  ASSERT_TRUE(ok.ok()) << ok.error().describe();
  EXPECT_EQ(ok.value().explorer.local.grid.size_z, 2.0);
  EXPECT_EQ(ok.value().explorer.local.clearance_hard_m, 0.35);
  EXPECT_EQ(ok.value().explorer.local.grid.vehicle_radius, 0.2);  // certified for the vehicle that flies
  // The hard clearance may not be below the vehicle: the error names the local planner's field.
  auto thin = explore::parseRunConfig("vehicle:\n  radius: 0.4\n", "c.yaml");
  ASSERT_FALSE(thin.ok());
  EXPECT_NE(thin.error().where.find("clearance_hard_m"), std::string::npos) << thin.error().describe();
  auto unknown = explore::parseRunConfig("local_planner:\n  window: 3\n", "c.yaml");
  EXPECT_EQ(unknown.error().where, "c.yaml:2: local_planner.window");
  // A config built in code that forgets the local planner's radius is refused.
  explore::RunConfig mismatch = explore::defaultRunConfig();
  mismatch.vehicle.radius = 0.2;
  EXPECT_EQ(mismatch.validate().error().where, "vehicle.radius");
}
