// The front end: the guide clipped to the window, RRT-Connect around blocked segments (spec/local.md LOCAL-3).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "omnitopo/planner/local/front_end.h"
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

// The default grid built from a frame at the origin that sees a 0.3 m square patch (x constant) centred at c.
LocalGrid gridOfPatchAt(const Vec3& c) {
  std::vector<Vec3> pts;
  scene::addPatch(pts, c);
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}, 0.15).value();
  EXPECT_TRUE(grid.build(scene::frameAt(Vec3::Zero(), pts)).ok());
  return grid;
}

}  // namespace

// spec: LOCAL-3
RC_GTEST_PROP(FrontEnd, pathIsFreeStartsAtTheVehicleAndStaysInTheWindow, ()) {
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}, 0.15).value();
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
    RC_ASSERT(length <= cfg.horizon_m + cfg.goal_shift_m + 1e-9);
  }
  // A free end has room to brake beyond it, along its last segment, inside the window.
  if (p.cut && !p.used_rrt) {
    const Vec3 u = (p.points.back() - p.points[p.points.size() - 2]).normalized();
    RC_ASSERT(grid.window().contains(p.points.back() + (cfg.window_edge_m - 1e-9) * u));
  }
  // Deterministic: the same grid, guide and seed give the same path.
  RC_ASSERT(frontEndPath(grid, Vec3::Zero(), guide, cfg).value().points == p.points);
}

// spec: LOCAL-3
TEST(FrontEnd, goesAroundAWallThatBlocksTheGuide) {
  std::vector<Vec3> pts;
  scene::addWallX(pts, 0.9, -1.0, 1.0, -1.5, 1.5);
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}, 0.15).value();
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

// A grid over flight bounds 20 x 20 x 1.6 m from 0.2 m up (the window is 1.5 m high there: it keeps half a cell
// from every bound).
LocalGrid gridInBounds(const Vec3& body, const std::vector<Vec3>& points_W = {}) {
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}, 0.15).value();
  EXPECT_TRUE(grid.build(scene::frameAt(body, points_W), Eigen::AlignedBox3d(Vec3(0, 0, 0.2), Vec3(20, 20, 1.8))).ok());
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
  EXPECT_FALSE(near.cut);
  EXPECT_EQ(near.points.back(), Vec3(11.5, 10, 1));
  // Further away: a free end, cut where braking from it still fits inside the window (2.75 - 0.9 m ahead).
  const auto far = frontEndPath(grid, start, {start, Vec3(18, 10, 1)}, FrontEndConfig{}).value();
  EXPECT_TRUE(far.cut);
  EXPECT_NEAR(far.points.back().x(), grid.window().max().x() - FrontEndConfig{}.window_edge_m, 1e-9);
}

// spec: LOCAL-3
TEST(FrontEnd, endsAtRestWhereTheGuideMeetsTheFlightBounds) {
  const LocalGrid grid = gridInBounds(Vec3(10, 1.0, 1));
  // A target 0.4 m from the bound: reached (a trajectory comes to rest there, nothing needs room beyond it).
  const auto to_target = frontEndPath(grid, Vec3(10, 1.0, 1), {Vec3(10, 0.4, 1)}, FrontEndConfig{}).value();
  EXPECT_TRUE(to_target.reaches_guide_end);
  EXPECT_EQ(to_target.points.back(), Vec3(10, 0.4, 1));
  // A guide that leaves the bounds: it ends, not cut, half a cell inside the window's face.
  const auto out = frontEndPath(grid, Vec3(10, 1.0, 1), {Vec3(10, -1, 1)}, FrontEndConfig{}).value();
  EXPECT_FALSE(out.cut);
  EXPECT_FALSE(out.reaches_guide_end);
  EXPECT_NEAR(out.points.back().y(), grid.window().min().y() + 0.05, 1e-9);
}

// spec: LOCAL-3
TEST(FrontEnd, aTargetBesideAWallMovesToTheNearestFreePoint) {
  // The guide runs along a wall 0.12 m away and ends beside it: the end moves out from the wall (within
  // goal_shift_m), not back along the guide, which stays as near the wall for a metre.
  std::vector<Vec3> wall;
  scene::addWallX(wall, 2.12, -1.0, 1.0, -0.5, 0.5);
  const Vec3 start(2.0, -2.0, 0.0), target(2.0, 0.0, 0.0);
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}, 0.15).value();
  ASSERT_TRUE(grid.build(scene::frameAt(start, wall)).ok());
  const FrontEndConfig cfg;
  ASSERT_FALSE(grid.free(target, cfg.margin_m));
  const auto r = frontEndPath(grid, start, {start, target}, cfg);
  ASSERT_TRUE(r.ok()) << r.error().describe();
  EXPECT_FALSE(r.value().cut);
  EXPECT_LE((r.value().points.back() - target).norm(), cfg.goal_shift_m + 1e-9);
  EXPECT_TRUE(grid.free(r.value().points.back(), cfg.margin_m));
}

// spec: LOCAL-3
TEST(FrontEnd, anEndAtRestMovesAwayFromANearSurface) {
  // A target 0.32 m before a surface is free (bound 0.27 m) but without goal_margin_m: a visit there would find
  // every corridor of the vehicle's width along the surface blocked. The end moves to where it has the margin.
  const LocalGrid grid = gridOfPatchAt(Vec3(1.82, 0, 0));
  const FrontEndConfig cfg;
  const Vec3 target(1.5, 0, 0);
  ASSERT_TRUE(grid.free(target, cfg.margin_m));
  ASSERT_FALSE(grid.free(target, cfg.goal_margin_m));
  const FrontEndPath p = frontEndPath(grid, Vec3::Zero(), {Vec3::Zero(), target}, cfg).value();
  EXPECT_FALSE(p.cut);
  EXPECT_FALSE(p.reaches_guide_end);
  EXPECT_GT((p.points.back() - target).norm(), 0.0);
  EXPECT_LE((p.points.back() - target).norm(), cfg.goal_shift_m + 1e-9);
  EXPECT_TRUE(grid.free(p.points.back(), cfg.goal_margin_m));
}

// spec: LOCAL-3
TEST(FrontEnd, aStartFreeOnlyWithoutTheMarginLeadsStraightOut) {
  // A surface 0.23 m ahead: the start's bound (0.17 m) is above the radius but below radius + margin.
  const LocalGrid grid = gridOfPatchAt(Vec3(0.23, 0, 0));
  const FrontEndConfig cfg;
  ASSERT_TRUE(grid.free(Vec3::Zero()));
  ASSERT_FALSE(grid.free(Vec3::Zero(), cfg.margin_m));
  const auto r = frontEndPath(grid, Vec3::Zero(), {Vec3(0, -2, 0)}, cfg);
  ASSERT_TRUE(r.ok()) << r.error().describe();
  const FrontEndPath& p = r.value();
  EXPECT_TRUE(p.escaped);
  EXPECT_EQ(p.points.front(), Vec3::Zero());
  EXPECT_LE(p.points[1].norm(), cfg.escape_m + 1e-9);
  EXPECT_TRUE(grid.free(p.points[1], cfg.margin_m));
  EXPECT_TRUE(ompl_front::segmentValid(
      p.points[0], p.points[1], [&](const Vec3& q) { return grid.free(q); }, 0.05));
  const auto free = [&](const Vec3& q) { return grid.free(q, cfg.margin_m); };
  for (std::size_t k = 1; k + 1 < p.points.size(); ++k)
    EXPECT_TRUE(ompl_front::segmentValid(p.points[k], p.points[k + 1], free, 0.05));
}

// spec: LOCAL-3
TEST(FrontEnd, startInsideAnObstacleIsAnError) {
  const LocalGrid grid = gridOfPatchAt(Vec3(0.05, 0, 0));
  EXPECT_EQ(frontEndPath(grid, Vec3::Zero(), {Vec3(2, 0, 0)}, FrontEndConfig{}).error().where, "front_end.start");
  FrontEndConfig bad;
  bad.rrt.seed = 0;
  EXPECT_EQ(bad.validate().error().where, "rrt.seed");
}
