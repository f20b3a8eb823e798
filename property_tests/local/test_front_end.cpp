// The front end: the guide clipped to the window, RRT-Connect around blocked segments (spec/local.md LOCAL-3).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "planner/local/front_end.h"
#include "scenes.h"

using namespace omnitopo;
using namespace omnitopo::planner;

namespace {

Vec3 genGuidePoint() {
  return Vec3(*rc::gen::inRange(-500, 500) / 100.0, *rc::gen::inRange(-500, 500) / 100.0,
              *rc::gen::inRange(-50, 50) / 100.0);
}

// Every segment free at the front end's own check step (half a cell) and margin.
void assertFreePolyline(const LocalGrid& grid, const std::vector<Vec3>& path, double margin) {
  const auto free = [&](const Vec3& p) { return grid.free(p, margin); };
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    RC_ASSERT(ompl_front::segmentValid(path[k], path[k + 1], free, 0.5 * grid.config().resolution));
}

}  // namespace

// spec: LOCAL-3
RC_GTEST_PROP(FrontEnd, pathIsFreeStartsAtTheVehicleAndStaysInTheWindow, ()) {
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}).value();
  RC_ASSERT(grid.build(scene::frameAt(Vec3::Zero(), *scene::genSpheres())).ok());
  std::vector<Vec3> guide(static_cast<std::size_t>(*rc::gen::inRange(1, 4)));
  for (Vec3& g : guide) g = genGuidePoint();
  FrontEndConfig cfg;
  const auto r = frontEndPath(grid, Vec3::Zero(), guide, cfg);
  if (!r.ok()) {
    RC_ASSERT(r.error().where == "front_end.goal" || r.error().where == "front_end.rrt");
    return;
  }
  const FrontEndPath& p = r.value();
  RC_ASSERT(p.points.size() >= 2u);
  RC_ASSERT(p.points.front() == Vec3::Zero());
  assertFreePolyline(grid, p.points, cfg.margin_m);
  for (const Vec3& q : p.points) RC_ASSERT(grid.inside(q));
  if (p.reaches_guide_end) RC_ASSERT((p.points.back() - guide.back()).norm() < 1e-9);
  if (!p.used_rrt) {
    double length = 0;
    for (std::size_t k = 0; k + 1 < p.points.size(); ++k) length += (p.points[k + 1] - p.points[k]).norm();
    RC_ASSERT(length <= cfg.horizon_m + 1e-9);
  }
  // Deterministic: the same grid, guide and seed give the same path.
  RC_ASSERT(frontEndPath(grid, Vec3::Zero(), guide, cfg).value().points == p.points);
}

// spec: LOCAL-3
TEST(FrontEnd, goesAroundAWallThatBlocksTheGuide) {
  std::vector<Vec3> pts;
  scene::addWallX(pts, 0.9, -1.0, 1.0, -1.5, 1.5);
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}).value();
  ASSERT_TRUE(grid.build(scene::frameAt(Vec3::Zero(), pts)).ok());
  const auto r = frontEndPath(grid, Vec3::Zero(), {Vec3::Zero(), Vec3(1.7, 0, 0)}, FrontEndConfig{});
  ASSERT_TRUE(r.ok()) << r.error().describe();
  EXPECT_TRUE(r.value().used_rrt);
  EXPECT_TRUE(r.value().reaches_guide_end);
  const auto free = [&](const Vec3& p) { return grid.free(p, FrontEndConfig{}.margin_m); };
  for (std::size_t k = 0; k + 1 < r.value().points.size(); ++k)
    EXPECT_TRUE(ompl_front::segmentValid(r.value().points[k], r.value().points[k + 1], free, 0.05));
}

// spec: LOCAL-3
TEST(FrontEnd, joinsTheGuideFromTheVehicle) {
  EXPECT_EQ(joinGuide(Vec3::Zero(), {Vec3(1, 0, 0)}), (std::vector<Vec3>{Vec3::Zero(), Vec3(1, 0, 0)}));
  EXPECT_EQ(joinGuide(Vec3(1, 0.1, 0), {Vec3::Zero(), Vec3(2, 0, 0), Vec3(2, 2, 0)}),
            (std::vector<Vec3>{Vec3(1, 0.1, 0), Vec3(2, 0, 0), Vec3(2, 2, 0)}));
  EXPECT_EQ(joinGuide(Vec3::Zero(), {Vec3::Zero()}), (std::vector<Vec3>{Vec3::Zero(), Vec3::Zero()}));
}

namespace {

// A grid over flight bounds 20 x 20 x 2 m (the window is 1.5 m high there: 0.25 m in from every bound).
LocalGrid gridInBounds(const Vec3& body, const std::vector<Vec3>& points_W = {}) {
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}).value();
  EXPECT_TRUE(grid.build(scene::frameAt(body, points_W), Eigen::AlignedBox3d(Vec3::Zero(), Vec3(20, 20, 2))).ok());
  return grid;
}

}  // namespace

// spec: LOCAL-3
TEST(FrontEnd, levelFlightIsNotCutByALowWindow) {
  // 0.75 m above and below the body: less than window_edge_m, which only level motion's braking never needs.
  const Vec3 start(10, 10, 1);
  const LocalGrid grid = gridInBounds(start);
  const auto near = frontEndPath(grid, start, {start, Vec3(11.5, 10, 1)}, FrontEndConfig{}).value();
  EXPECT_TRUE(near.reaches_guide_end);
  EXPECT_EQ(near.points.back(), Vec3(11.5, 10, 1));
  // Further away: a free end, cut where braking from it still fits inside the window (2.75 - 0.9 m ahead).
  const auto far = frontEndPath(grid, start, {start, Vec3(18, 10, 1)}, FrontEndConfig{}).value();
  EXPECT_FALSE(far.reaches_guide_end);
  EXPECT_NEAR(far.points.back().x(), grid.window().max().x() - FrontEndConfig{}.window_edge_m, 1e-9);
}

// spec: LOCAL-3
TEST(FrontEnd, startInsideAnObstacleIsAnError) {
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}).value();
  std::vector<Vec3> pts;
  scene::addPatch(pts, Vec3(0.05, 0, 0));
  ASSERT_TRUE(grid.build(scene::frameAt(Vec3::Zero(), pts)).ok());
  EXPECT_EQ(frontEndPath(grid, Vec3::Zero(), {Vec3(2, 0, 0)}, FrontEndConfig{}).error().where, "front_end.start");
  FrontEndConfig bad;
  bad.rrt.seed = 0;
  EXPECT_EQ(bad.validate().error().where, "rrt.seed");
}
