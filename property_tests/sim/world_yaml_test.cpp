// Tests of sim/world_yaml.h: the data folder's worlds load, and every kind of bad input is a clear error.

#include <gtest/gtest.h>

#include "omnitopo/sim/world_yaml.h"
#include "property_tests/sim/test_util.h"

namespace omnitopo::sim {
namespace {

using test::dataWorld;

std::string errorOf(const Result<World>& r) { return r.ok() ? std::string("(no error)") : r.error().describe(); }

Result<World> parse(const std::string& yaml) { return parseWorld(yaml, "w.yaml", "/nonexistent"); }

const char* kMinimal = "bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nstart: [1, 1, 1]\n";

// spec: SIM-1
TEST(SimWorldYaml, dataWorldsLoadWithTheirBoundsAndStart) {
  struct Expected {
    const char* file;
    Vec3 min, max, start;
    std::size_t points, boxes, cylinders;
  };
  const Expected cases[] = {
      {"darpa_tunnel.yaml", {-23, -3, 0}, {19, 17, 2}, {0, 0, 1}, 118200, 0, 0},
      {"pillar.yaml", {-10, -15, 0}, {10, 15, 2}, {0, 0, 1}, 144640, 0, 0},
      {"cmu_forest_50.yaml", {20, 10, 0}, {70, 60, 2}, {45, 35, 1}, 0, 0, 52},
      {"maze_6x6.yaml", {0, 0, 0}, {18, 18, 2}, {1.5, 1.5, 1}, 0, 0, 0},
      {"rooms.yaml", {0, 0, 0}, {24, 16, 2.5}, {1, 8, 1.2}, 0, 0, 0},
  };
  for (const Expected& e : cases) {
    SCOPED_TRACE(e.file);
    const Result<World> w = loadWorld(dataWorld(e.file));
    ASSERT_TRUE(w.ok()) << errorOf(w);
    EXPECT_EQ(w.value().bounds.min, e.min);
    EXPECT_EQ(w.value().bounds.max, e.max);
    EXPECT_EQ(w.value().start, e.start);
    EXPECT_EQ(w.value().points_W.size(), e.points);
    EXPECT_EQ(w.value().cylinders.size(), e.cylinders);
    if (e.boxes) {
      EXPECT_EQ(w.value().boxes.size(), e.boxes);
    }
    EXPECT_TRUE(checkStartClear(w.value(), 0.15).ok());
    EXPECT_FALSE(w.value().name.empty());
  }
}

// spec: SIM-1
TEST(SimWorldYaml, minimalWorldAndPrimitives) {
  const std::string yaml = std::string(kMinimal) +
                           "obstacles:\n  - box: {min: [2, 2, 0], max: [3, 3, 2]}\n"
                           "  - cylinder: {center: [3, 1], radius: 0.2, z: [0, 2]}\n";
  const Result<World> w = parse(yaml);
  ASSERT_TRUE(w.ok()) << errorOf(w);
  ASSERT_EQ(w.value().boxes.size(), 1u);
  ASSERT_EQ(w.value().cylinders.size(), 1u);
  EXPECT_EQ(w.value().cylinders[0].radius, 0.2);
}

// spec: SIM-1
TEST(SimWorldYaml, malformedYamlReportsTheLine) {
  const Result<World> w = parse("bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nstart: [1, 1, 1\nname: x\n");
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("malformed YAML"), std::string::npos) << errorOf(w);
  EXPECT_EQ(w.error().where.rfind("w.yaml:", 0), 0u) << errorOf(w);
  EXPECT_TRUE(w.error().where.find(":2:") != std::string::npos || w.error().where.find(":3:") != std::string::npos)
      << errorOf(w);
}

// spec: SIM-1
TEST(SimWorldYaml, unknownKeyIsAnErrorWithLineAndKey) {
  const Result<World> top = parse(std::string(kMinimal) + "colour: red\n");
  ASSERT_FALSE(top.ok());
  EXPECT_NE(top.error().message.find("unknown key 'colour'"), std::string::npos) << errorOf(top);
  EXPECT_EQ(top.error().where, "w.yaml:3:1");
  const Result<World> nested = parse("bounds: {min: [0, 0, 0], max: [4, 4, 2], mid: [1, 1, 1]}\nstart: [1, 1, 1]\n");
  ASSERT_FALSE(nested.ok());
  EXPECT_NE(nested.error().message.find("'bounds'"), std::string::npos) << errorOf(nested);
  EXPECT_NE(nested.error().message.find("unknown key 'mid'"), std::string::npos) << errorOf(nested);
  const Result<World> obstacle =
      parse(std::string(kMinimal) + "obstacles:\n  - sphere: {center: [1, 1, 1], radius: 1}\n");
  ASSERT_FALSE(obstacle.ok());
  EXPECT_NE(obstacle.error().message.find("obstacles[0]"), std::string::npos) << errorOf(obstacle);
  EXPECT_EQ(obstacle.error().where.rfind("w.yaml:4:", 0), 0u) << errorOf(obstacle);
}

// spec: SIM-1
TEST(SimWorldYaml, wrongTypesAndLengthsNameTheField) {
  const struct {
    const char* yaml;
    const char* field;
  } cases[] = {
      {"bounds: {min: [0, 0], max: [4, 4, 2]}\nstart: [1, 1, 1]\n", "bounds.min"},
      {"bounds: {min: [0, 0, 0], max: [4, x, 2]}\nstart: [1, 1, 1]\n", "bounds.max[1]"},
      {"bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nstart: 3\n", "start"},
      {"bounds: [0, 0, 0]\nstart: [1, 1, 1]\n", "bounds"},
      {"start: [1, 1, 1]\n", "world.bounds"},
      {"bounds: {min: [0, 0, 0], max: [4, 4, 2]}\n", "world.start"},
      {"bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nstart: [1, 1, .nan]\n", "start[2]"},
      {"bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nstart: [1, 1, 1]\nobstacles:\n  - cylinder: {center: [1, 1], "
       "radius: -1, z: [0, 1]}\n",
       "obstacles[0].cylinder.radius"},
      {"bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nstart: [1, 1, 1]\nobstacles:\n  - box: {min: [3, 3, 3], max: [2, "
       "4, 4]}\n",
       "obstacles[0].box"},
      {"bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nstart: [1, 1, 1]\nmap: {file: a.pcd, transform: [[1, 0, 0, 0], "
       "[0, 1, 0, 0], [0, 0, 1, 0]]}\n",
       "map.transform"},
      {"bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nstart: [1, 1, 1]\nmap: {file: a.obj}\n", "map.file"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.yaml);
    const Result<World> w = parse(c.yaml);
    ASSERT_FALSE(w.ok());
    EXPECT_NE(w.error().message.find(std::string("'") + c.field + "'"), std::string::npos) << errorOf(w);
    EXPECT_NE(w.error().where.find("w.yaml:"), std::string::npos) << errorOf(w);
  }
}

// spec: SIM-1
TEST(SimWorldYaml, invertedBoundsAndStartOutsideAreErrors) {
  const Result<World> inverted = parse("bounds: {min: [0, 5, 0], max: [4, 4, 2]}\nstart: [1, 1, 1]\n");
  ASSERT_FALSE(inverted.ok());
  EXPECT_NE(inverted.error().message.find("inverted bounds"), std::string::npos) << errorOf(inverted);
  EXPECT_NE(inverted.error().message.find("min.y"), std::string::npos) << errorOf(inverted);
  const Result<World> equal = parse("bounds: {min: [0, 0, 2], max: [4, 4, 2]}\nstart: [1, 1, 1]\n");
  ASSERT_FALSE(equal.ok());
  EXPECT_NE(equal.error().message.find("min.z"), std::string::npos) << errorOf(equal);
  const Result<World> outside = parse("bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nstart: [1, 5, 1]\n");
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().message.find("outside the bounds"), std::string::npos) << errorOf(outside);
  EXPECT_EQ(outside.error().where, "w.yaml:2:8");
}

// spec: SIM-1
TEST(SimWorldYaml, startInsideOrTooCloseToAnObstacle) {
  const Result<World> inside =
      parse(std::string(kMinimal) + "obstacles:\n  - box: {min: [0.5, 0.5, 0.5], max: [1.5, 1.5, 1.5]}\n");
  ASSERT_FALSE(inside.ok());
  EXPECT_NE(inside.error().message.find("box 0"), std::string::npos) << errorOf(inside);
  EXPECT_NE(inside.error().message.find("w.yaml:4:"), std::string::npos) << errorOf(inside);
  // 0.1 m from a cylinder surface: free for a point, not for the 0.15 m vehicle.
  const Result<World> close =
      parse(std::string(kMinimal) + "obstacles:\n  - cylinder: {center: [1.3, 1], radius: 0.2, z: [0, 2]}\n");
  ASSERT_FALSE(close.ok());
  EXPECT_NE(close.error().message.find("cylinder 0"), std::string::npos) << errorOf(close);
  WorldLoadConfig small;
  small.vehicle_radius = 0.05;
  EXPECT_TRUE(
      parseWorld(std::string(kMinimal) + "obstacles:\n  - cylinder: {center: [1.3, 1], radius: 0.2, z: [0, 2]}\n",
                 "w.yaml", "/nonexistent", small)
          .ok());
}

// spec: SIM-1 SIM-2
TEST(SimWorldYaml, missingAndCorruptMapFiles) {
  const auto dir = test::tempDir("yaml_maps");
  const std::string head = "bounds: {min: [0, 0, 0], max: [4, 4, 2]}\nstart: [1, 1, 1]\nmap:\n  file: ";
  const Result<World> missing = loadWorld(test::writeFile(dir, "missing.yaml", head + "nothere.pcd\n"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("map file not found"), std::string::npos) << errorOf(missing);
  EXPECT_NE(missing.error().where.find("missing.yaml:4:"), std::string::npos) << errorOf(missing);

  test::writeFile(dir, "bad.pcd",
                  "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nPOINTS 3\nDATA ascii\n1 2 3\n");
  const Result<World> truncated = loadWorld(test::writeFile(dir, "bad_pcd.yaml", head + "bad.pcd\n"));
  ASSERT_FALSE(truncated.ok());
  EXPECT_NE(truncated.error().message.find("corrupt point cloud"), std::string::npos) << errorOf(truncated);
  EXPECT_NE(truncated.error().message.find("truncated"), std::string::npos) << errorOf(truncated);

  test::writeFile(dir, "bad.stl", std::string(80, ' ') + std::string("\x05\0\0\0", 4) + std::string(60, '\0'));
  const Result<World> stl = loadWorld(test::writeFile(dir, "bad_stl.yaml", head + "bad.stl\n"));
  ASSERT_FALSE(stl.ok());
  EXPECT_NE(stl.error().message.find("corrupt mesh"), std::string::npos) << errorOf(stl);
  EXPECT_NE(stl.error().message.find("declares 5 triangles"), std::string::npos) << errorOf(stl);
}

// spec: SIM-1
TEST(SimWorldYaml, mapScaleAndTransformApplyInOrder) {
  const auto dir = test::tempDir("yaml_transform");
  test::writeFile(dir, "p.pcd",
                  "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  const Result<World> w = loadWorld(test::writeFile(
      dir, "t.yaml",
      "bounds: {min: [0, 0, 0], max: [40, 40, 40]}\nstart: [30, 30, 30]\nmap:\n  file: p.pcd\n  scale: 2\n"
      "  transform: [[0, -1, 0, 10], [1, 0, 0, 0], [0, 0, 1, 1], [0, 0, 0, 1]]\n"));
  ASSERT_TRUE(w.ok()) << errorOf(w);
  ASSERT_EQ(w.value().points_W.size(), 1u);
  // scale: (2, 4, 6); rotate +90 deg about z: (-4, 2, 6); translate: (6, 2, 7).
  EXPECT_TRUE(w.value().points_W[0].isApprox(Point3f(6, 2, 7))) << w.value().points_W[0].transpose();
}

}  // namespace
}  // namespace omnitopo::sim
