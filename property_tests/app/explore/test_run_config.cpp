// Run config YAML: defaults, overrides nested as the structs nest, errors that name file, line and the full key,
// and the printed config that reads back to itself.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/app/explore/run_config.h"

using namespace omnitopo;

namespace {

// The YAML that sets the key at `path` (dots between its parts) to `value`, nested as the path nests.
std::string yamlSetting(const std::string& path, const std::string& value) {
  std::string out, indent;
  std::size_t from = 0;
  for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', from)) {
    out += indent + path.substr(from, dot - from) + ":\n";
    indent += "  ";
    from = dot + 1;
  }
  return out + indent + path.substr(from) + ": " + value + "\n";
}

// Every key of j (a config's JSON) with its path.
void leaves(const nlohmann::json& j, const std::string& path,
            const std::function<void(const std::string&, const nlohmann::json&)>& f) {
  for (const auto& [k, v] : j.items()) {
    const std::string p = path.empty() ? k : path + "." + k;
    if (v.is_object())
      leaves(v, p, f);
    else
      f(p, v);
  }
}

}  // namespace

// spec: EXPL-9
TEST(RunConfig, overridesAndErrorsWithLines) {
  auto ok = explore::parseRunConfig("vehicle:\n  v_max: 1.5\nsensor:\n  d_max: 4.0\n", "c.yaml");
  ASSERT_TRUE(ok.ok()) << ok.error().describe();
  EXPECT_EQ(ok.value().vehicle.v_max, 1.5);
  EXPECT_EQ(ok.value().explorer.graph.descriptor.d_max, 4.0);  // follows the sensor
  auto nested = explore::parseRunConfig("explorer:\n  graph:\n    descriptor:\n      min_support: 3\n", "c.yaml");
  ASSERT_TRUE(nested.ok()) << nested.error().describe();
  EXPECT_EQ(nested.value().explorer.graph.descriptor.min_support, 3);
  auto unknown = explore::parseRunConfig("explorer:\n  reach_radius: 0.2\n  speed: 3\n", "c.yaml");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().where, "c.yaml:3: explorer.speed");
  auto section = explore::parseRunConfig("planner: {}\n", "c.yaml");
  EXPECT_EQ(section.error().where, "c.yaml:1: planner");
  auto type = explore::parseRunConfig("sim:\n  max_sim_time_s: soon\n", "c.yaml");
  EXPECT_EQ(type.error().where, "c.yaml:2: sim.max_sim_time_s");
  auto malformed = explore::parseRunConfig("sim: [1, 2\n", "c.yaml");
  EXPECT_FALSE(malformed.ok());
  // A key that is a sequence, a mapping or an alias of one is an error at its place, never a thrown exception.
  for (const char* text : {"explorer:\n  [a, b]: 1\n", "sensor:\n  d_max: 5\nexplorer:\n  ? {a: 1}\n  : 2\n",
                           "explorer: &a\n  reach_radius: 0.3\nsensor:\n  *a : 3\n"}) {
    auto key = explore::parseRunConfig(text, "c.yaml");
    ASSERT_FALSE(key.ok()) << text;
    EXPECT_NE(key.error().message.find("plain words"), std::string::npos) << key.error().describe();
  }
  EXPECT_EQ(explore::parseRunConfig("explorer:\n  [a, b]: 1\n", "c.yaml").error().where, "c.yaml:2: explorer");
  auto deep = explore::parseRunConfig("sim: " + std::string(100, '[') + std::string(100, ']') + "\n", "c.yaml");
  EXPECT_NE(deep.error().message.find("nested more than 64"), std::string::npos) << deep.error().describe();
  auto choice = explore::parseRunConfig("explorer:\n  graph:\n    frontier:\n      placement: somewhere\n", "c.yaml");
  EXPECT_NE(choice.error().message.find("clearance"), std::string::npos);
  EXPECT_EQ(choice.error().where, "c.yaml:4: explorer.graph.frontier.placement");
  auto invalid = explore::parseRunConfig("vehicle:\n  v_max: -1\n", "c.yaml");
  EXPECT_EQ(invalid.error().where, "c.yaml:2: vehicle.v_max");
  EXPECT_FALSE(explore::loadRunConfig("/nonexistent/config.yaml").ok());
}

// spec: EXPL-9
TEST(RunConfig, aKeyInTheWrongPlaceNamesWhereItIs) {
  // The vehicle's limits are one value (vehicle.*), not the explorer's.
  auto moved = explore::parseRunConfig("explorer:\n  v_max: 2.2\n", "c.yaml");
  ASSERT_FALSE(moved.ok());
  EXPECT_EQ(moved.error().where, "c.yaml:2: explorer.v_max");
  EXPECT_NE(moved.error().message.find("vehicle.v_max"), std::string::npos) << moved.error().message;
  auto flat = explore::parseRunConfig("descriptor:\n  min_support: 3\n", "c.yaml");
  EXPECT_NE(flat.error().message.find("explorer.graph.descriptor"), std::string::npos) << flat.error().message;
}

// spec: EXPL-9
TEST(RunConfig, aValidationErrorNamesTheUsersKey) {
  // Set in the file: its line.
  auto set = explore::parseRunConfig("explorer:\n  graph:\n    descriptor:\n      min_support: 0\n", "c.yaml");
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.error().where, "c.yaml:4: explorer.graph.descriptor.min_support");
  auto local = explore::parseRunConfig("explorer:\n  local:\n    grid:\n      size_z: 0.1\n", "c.yaml");
  EXPECT_EQ(local.error().where, "c.yaml:4: explorer.local.grid.size_z");
  auto sensor = explore::parseRunConfig("sensor:\n  rate_hz: -2\n", "c.yaml");
  EXPECT_EQ(sensor.error().where, "c.yaml:2: sensor.rate_hz");
  auto dense = explore::parseRunConfig("dense:\n  viewpoint:\n    r_step: 0\n", "c.yaml");
  EXPECT_EQ(dense.error().where, "c.yaml:3: dense.viewpoint.r_step");
  // Not set in the file (a default that no longer fits what was set): the file and the full key, which can be set.
  auto fast = explore::parseRunConfig("vehicle:\n  v_max: 2.2\n", "c.yaml");
  ASSERT_FALSE(fast.ok());
  EXPECT_EQ(fast.error().where, "c.yaml: explorer.local.front_end.window_edge_m");
  auto roomy = explore::parseRunConfig(
      "vehicle:\n  v_max: 2.2\nexplorer:\n  local:\n    front_end:\n      window_edge_m: 1.2\n", "c.yaml");
  EXPECT_TRUE(roomy.ok()) << roomy.error().describe();
}

// spec: EXPL-9
TEST(RunConfig, everyNumberKeyRefusesNaNNamingItself) {
  // The whole declared list: a NaN in any real-valued key is refused, and the error names that key and its line.
  std::size_t keys = 0;
  leaves(explore::runConfigJson(explore::defaultRunConfig()), "",
         [&](const std::string& path, const nlohmann::json& v) {
           if (!v.is_number_float()) return;
           ++keys;
           const std::string text = yamlSetting(path, ".nan");
           const int line = static_cast<int>(std::count(path.begin(), path.end(), '.')) + 1;
           auto r = explore::parseRunConfig(text, "c.yaml");
           ASSERT_FALSE(r.ok()) << path << " accepted NaN";
           EXPECT_EQ(r.error().where, "c.yaml:" + std::to_string(line) + ": " + path) << r.error().describe();
         });
  EXPECT_GT(keys, 80u);
}

// spec: EXPL-9
TEST(RunConfig, thePrintedDefaultsListEveryKeyAndReadBack) {
  const explore::RunConfig d = explore::defaultRunConfig();
  const std::string text = explore::printRunConfig(d);
  auto back = explore::parseRunConfig(text, "printed.yaml");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(explore::runConfigJson(back.value()), explore::runConfigJson(d));
  // Every key is printed with its unit where it has one.
  EXPECT_NE(text.find("  v_max: 2  # [m/s]"), std::string::npos) << text.substr(0, 2000);
  EXPECT_NE(text.find("window_edge_m: 0.9  # [m]"), std::string::npos);
  EXPECT_NE(text.find("local_motion: optimised  # {optimised, follower}"), std::string::npos);
  leaves(explore::runConfigJson(d), "", [&](const std::string& path, const nlohmann::json&) {
    const std::string leaf = path.substr(path.rfind('.') + 1);
    EXPECT_NE(text.find(leaf + ": "), std::string::npos) << path;
  });
}

// spec: EXPL-9
RC_GTEST_PROP(RunConfig, aPrintedConfigReadsBackToItself, ()) {
  // Random values on random keys (each a valid config or refused as a whole): what is accepted prints and reads
  // back to the same config, key for key.
  std::vector<std::pair<std::string, nlohmann::json>> keys;
  leaves(explore::runConfigJson(explore::defaultRunConfig()), "",
         [&](const std::string& path, const nlohmann::json& v) { keys.emplace_back(path, v); });
  std::string text;
  const int n = *rc::gen::inRange(1, 6);
  for (int k = 0; k < n; ++k) {
    const auto& [path, v] = keys[*rc::gen::inRange<std::size_t>(0, keys.size())];
    std::string value;
    if (v.is_boolean())
      value = *rc::gen::arbitrary<bool>() ? "true" : "false";
    else if (v.is_number_float())
      value = std::to_string(v.get<double>() * *rc::gen::inRange(50, 200) / 100.0 + *rc::gen::inRange(0, 3) * 1e-7);
    else if (v.is_number())
      value = std::to_string(v.get<long long>() + *rc::gen::inRange(0, 3));
    else
      value = v.get<std::string>();
    text = yamlSetting(path, value);  // one key at a time: several would need merged sections
    auto r = explore::parseRunConfig(text, "r.yaml");
    if (!r.ok()) continue;
    auto back = explore::parseRunConfig(explore::printRunConfig(r.value()), "printed.yaml");
    RC_ASSERT(back.ok());
    RC_ASSERT(explore::runConfigJson(back.value()) == explore::runConfigJson(r.value()));
  }
}

// spec: EXPL-9
TEST(RunConfig, theVehicleRadiusReachesEveryPart) {
  auto ok = explore::parseRunConfig(
      "vehicle:\n  radius: 0.2\nexplorer:\n  local:\n    grid:\n      size_z: 2.0\n    clearance_hard_m: 0.35\n",
      "c.yaml");
  ASSERT_TRUE(ok.ok()) << ok.error().describe();
  EXPECT_EQ(ok.value().explorer.local.grid.size_z, 2.0);
  EXPECT_EQ(ok.value().explorer.local.clearance_hard_m, 0.35);
  EXPECT_EQ(ok.value().vehicle.radius, 0.2);
  // A wider body than the sight corridor cannot fly through nodes, and the hard clearance may not be below the
  // vehicle: the errors name the keys that no longer fit, not set in the file.
  auto wide = explore::parseRunConfig("vehicle:\n  radius: 0.4\n", "c.yaml");
  ASSERT_FALSE(wide.ok());
  EXPECT_EQ(wide.error().where, "c.yaml: explorer.fly_through_nodes") << wide.error().describe();
  auto thin = explore::parseRunConfig("vehicle:\n  radius: 0.4\nexplorer:\n  fly_through_nodes: false\n", "c.yaml");
  ASSERT_FALSE(thin.ok());
  EXPECT_EQ(thin.error().where, "c.yaml: explorer.local.clearance_hard_m") << thin.error().describe();
  auto unknown = explore::parseRunConfig("explorer:\n  local:\n    window: 3\n", "c.yaml");
  EXPECT_EQ(unknown.error().where, "c.yaml:3: explorer.local.window");
}
