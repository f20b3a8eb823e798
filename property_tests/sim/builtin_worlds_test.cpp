// Tests of sim/builtin_worlds.h: determinism by seed, free start, connected corridors.

#include <chrono>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/sim/builtin_worlds.h"
#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/world_source.h"

namespace omnitopo::sim {
namespace {

// Field by field with ==: equal doubles are equal bits here (no NaN, and -0 is never generated).
bool same(const Box& a, const Box& b) { return a.min == b.min && a.max == b.max; }
bool same(const Cylinder& a, const Cylinder& b) {
  return a.center == b.center && a.radius == b.radius && a.z_min == b.z_min && a.z_max == b.z_max;
}
bool same(const Passage& a, const Passage& b) {
  return a.a == b.a && a.b == b.b && a.half_width == b.half_width && a.z_min == b.z_min && a.z_max == b.z_max;
}
template <class T>
bool same(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

bool identical(const World& a, const World& b) {
  return a.name == b.name && a.solid == b.solid && a.start == b.start && same(a.bounds, b.bounds) &&
         same(a.passages, b.passages) && same(a.free_boxes, b.free_boxes) && same(a.boxes, b.boxes) &&
         same(a.cylinders, b.cylinders);
}

/// Free cells whose centre is inside the bounds.
std::size_t freeInBounds(const GroundTruth& gt) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < gt.cellCount(); ++i) {
    if (gt.occupiedIndex(i)) continue;
    const Vec3 c = gt.cellCenter(gt.cellAt(i));
    n += (c.array() > gt.bounds().min.array()).all() && (c.array() < gt.bounds().max.array()).all();
  }
  return n;
}

// spec: SIM-7
TEST(SimBuiltinWorlds, namesAndDescriptions) {
  const std::vector<std::string> names = builtinWorldNames();
  EXPECT_EQ(names, (std::vector<std::string>{"corridor", "forest", "tunnel"}));
  for (const std::string& n : names) EXPECT_FALSE(builtinWorldDescription(n).empty());
  EXPECT_EQ(makeWorld("corridor", 1).value().name, "corridor");
  EXPECT_EQ(makeWorld(std::string(OMNITOPO_DATA_DIR) + "/worlds/maze_6x6.yaml", 1).value().name, "maze_6x6");
  EXPECT_FALSE(makeWorld("/nonexistent/w.yaml", 1).ok());
  const Result<World> bad = makeWorld("moon", 1);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("corridor, forest, tunnel"), std::string::npos);
}

// spec: SIM-7
RC_GTEST_PROP(SimBuiltinWorlds, sameSeedSameWorldStartClear, (std::uint64_t seed)) {
  for (const std::string& name : builtinWorldNames()) {
    const World a = makeBuiltinWorld(name, seed).value();
    const World b = makeBuiltinWorld(name, seed).value();
    RC_ASSERT(identical(a, b));
    RC_ASSERT(a.validate().ok());
    RC_ASSERT(checkStartClear(a, 0.15).ok());
    if (name != "corridor") RC_ASSERT(!identical(a, makeBuiltinWorld(name, seed + 1).value()));
  }
}

// spec: SIM-7 SIM-6
TEST(SimBuiltinWorlds, corridorsAreConnectedToTheStart) {
  GroundTruthConfig coarse;
  coarse.resolution = 0.2;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (const std::string& name : builtinWorldNames()) {
      SCOPED_TRACE(name + " seed " + std::to_string(seed));
      const World w = makeBuiltinWorld(name, seed).value();
      const GroundTruth gt = GroundTruth::build(w, name == "corridor" ? GroundTruthConfig{} : coarse).value();
      // At 0.2 m the body radius is one cell, so that the dilation reaches the cells along floor and walls.
      const ReachableSet r = computeReachable(gt, w.start, name == "corridor" ? 0.15 : 0.2).value();
      const double fraction = static_cast<double>(r.volume.count()) / static_cast<double>(freeInBounds(gt));
      EXPECT_GT(fraction, name == "corridor" ? 0.97 : 0.95);
      if (name == "forest") {
        EXPECT_GT(w.cylinders.size(), 90u);
        EXPECT_LE(w.cylinders.size(), 100u);
      }
    }
  }
}

// spec: SIM-7
TEST(SimBuiltinWorlds, tunnelAtFullResolution) {
  const World w = makeBuiltinWorld("tunnel", 1).value();
  const auto t0 = std::chrono::steady_clock::now();
  const GroundTruth gt = GroundTruth::build(w).value();
  const auto t1 = std::chrono::steady_clock::now();
  const ReachableSet r = computeReachable(gt, w.start, 0.15).value();
  const auto t2 = std::chrono::steady_clock::now();
  const double build_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double reach_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  const double res3 = 1e-3;
  std::printf(
      "[ sim ] tunnel seed 1 at 0.1 m: %d x %d x %d = %zu cells, ground truth %zu bytes built in %.0f ms; "
      "reachable %.0f m^3 (%zu bytes) in %.0f ms; %zu passages\n",
      gt.dims().x(), gt.dims().y(), gt.dims().z(), gt.cellCount(), gt.memoryBytes(), build_ms,
      static_cast<double>(r.volume.count()) * res3, r.memoryBytes(), reach_ms, w.passages.size());
  EXPECT_EQ(gt.memoryBytes(), gt.cellCount());
  EXPECT_GT(static_cast<double>(r.volume.count()) / static_cast<double>(freeInBounds(gt)), 0.95);
}

}  // namespace
}  // namespace omnitopo::sim
