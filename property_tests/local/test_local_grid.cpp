// The local grid and its distance field (spec/local.md LOCAL-1, LOCAL-2).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "omnitopo/planner/local/local_grid.h"
#include "scenes.h"

using namespace omnitopo;
using namespace omnitopo::planner;

namespace {

LocalGrid makeGrid(double size_xy = 3.0, double size_z = 1.5) {
  LocalGridConfig cfg;
  cfg.size_xy = size_xy;
  cfg.size_z = size_z;
  cfg.min_support = 1;
  cfg.near_support_m2 = 0.0;  // every point is an obstacle: the field is then checked against the points themselves
  return LocalGrid::create(cfg, 0.15).value();
}

// Points within ±1.2 m (x, y) and ±0.5 m (z) of the origin: inside a 3 x 3 x 1.5 m grid around it.
rc::Gen<std::vector<Vec3>> genPoints(int n_max) {
  return rc::gen::container<std::vector<Vec3>>(
      static_cast<std::size_t>(*rc::gen::inRange(0, n_max)),
      rc::gen::apply([](int x, int y, int z) { return Vec3(x / 1000.0, y / 1000.0, z / 1000.0); },
                     rc::gen::inRange(-1200, 1200), rc::gen::inRange(-1200, 1200), rc::gen::inRange(-500, 500)));
}

Vec3 genPositionIn(const Eigen::AlignedBox3d& box) {
  Vec3 p;
  for (int d = 0; d < 3; ++d) p[d] = box.min()[d] + (box.max()[d] - box.min()[d]) * *rc::gen::inRange(0, 1001) / 1000.0;
  return p;
}

double nearestPoint(const std::vector<Vec3>& pts, const Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Vec3& x : pts) d = std::min(d, (x - p).norm());
  return d;
}

}  // namespace

// spec: LOCAL-2
RC_GTEST_PROP(LocalGrid, distanceFieldIsExactAtCellCentres, ()) {
  LocalGrid grid = makeGrid();
  const auto pts = *genPoints(40);
  RC_ASSERT(grid.build(scene::frameAt(Vec3::Zero(), pts, *rc::gen::inRange(0, 628) / 100.0)).ok());
  grid.computeDistanceField();
  const double r = grid.config().resolution, half_diagonal = 0.5 * std::sqrt(3.0) * r;
  const Vec3 origin = grid.window().min() - Vec3::Constant(grid.vehicleRadius() + r);
  for (int q = 0; q < 20; ++q) {
    const Vec3 p = genPositionIn(grid.window());
    const Vec3 c = origin + r * (((p - origin) / r).array().floor() + 0.5).matrix();
    const auto nearest = grid.nearestOccupiedBruteForce(c);
    if (!nearest) {
      RC_ASSERT(grid.clearance(c, nullptr) > 3.0);
      continue;
    }
    RC_ASSERT(std::abs(grid.clearance(c, nullptr) + half_diagonal - (*nearest - c).norm()) < 1e-6);
  }
}

// spec: LOCAL-2
TEST(LocalGrid, distanceFieldSaturatesBeyondItsSixteenBitRange) {
  // 1 cm cells over 3.2 m: 320 cells on a side, so the far corner is more than 255 cells (65534 cells²) away.
  LocalGridConfig cfg;
  cfg.size_xy = 3.2;
  cfg.size_z = 0.05;
  cfg.resolution = 0.01;
  cfg.min_support = 1;
  cfg.near_support_m2 = 0.0;
  LocalGrid grid = LocalGrid::create(cfg, 0.0).value();
  const std::size_t cells = 320u * 320u * 5u;
  EXPECT_GE(grid.bytes(), 2 * cells);  // two bytes a cell, plus blocks and line scratch
  EXPECT_LT(grid.bytes(), 2 * cells + cells / 32 + 10000);
  const Vec3 corner(-1.595, -1.595, 0.005);  // the centre of cell (0, 0, 3)
  ASSERT_TRUE(grid.build(scene::frameAt(Vec3::Zero(), {corner})).ok());
  ASSERT_EQ(grid.stats().occupied_cells, 1u);
  grid.computeDistanceField();
  const double h = cfg.resolution, half_diagonal = 0.5 * std::sqrt(3.0) * h;
  const auto distance = [&](const Vec3& c) { return grid.clearance(c, nullptr) + half_diagonal; };
  EXPECT_NEAR(distance(corner + Vec3(2.0, 0.0, 0.0)), 2.0, 1e-6);                     // 200 cells: exact
  EXPECT_NEAR(distance(corner + Vec3(1.5, 1.5, 0.0)), std::hypot(1.5, 1.5), 1e-6);    // 212 cells: exact
  EXPECT_NEAR(distance(corner + Vec3(3.0, 3.0, 0.0)), std::sqrt(65534.0) * h, 1e-6);  // 424 cells: saturated
}

// spec: LOCAL-2
RC_GTEST_PROP(LocalGrid, clearanceBoundNeverExceedsTheDistanceToAnyPoint, ()) {
  LocalGrid grid = makeGrid();
  const auto pts = *genPoints(40);
  RC_ASSERT(grid.build(scene::frameAt(Vec3::Zero(), pts, *rc::gen::inRange(0, 628) / 100.0)).ok());
  for (int q = 0; q < 30; ++q) {
    const Vec3 p = genPositionIn(grid.window());
    RC_ASSERT(grid.clearanceBound(p) <= nearestPoint(pts, p) + 1e-9);
    RC_ASSERT(grid.free(p) == (grid.clearanceBound(p) >= grid.vehicleRadius()));
  }
  RC_ASSERT(grid.clearanceBound(grid.window().max() + Vec3(0.01, 0, 0)) < 0.0);
}

// spec: LOCAL-2
RC_GTEST_PROP(LocalGrid, clearanceBoundIsTheNearestOccupiedCentreUpToItsRange, ()) {
  LocalGrid grid = makeGrid();
  const auto pts = *genPoints(40);
  RC_ASSERT(grid.build(scene::frameAt(Vec3::Zero(), pts)).ok());
  const double range = grid.config().bound_range_m, half_diagonal = 0.5 * std::sqrt(3.0) * grid.config().resolution;
  for (int q = 0; q < 30; ++q) {
    const Vec3 p = genPositionIn(grid.window());
    const auto nearest = grid.nearestOccupiedBruteForce(p);
    const double expected = std::min(range, nearest ? (*nearest - p).norm() : range) - half_diagonal;
    RC_ASSERT(std::abs(grid.clearanceBound(p) - expected) < 1e-9);
  }
}

// spec: LOCAL-2
RC_GTEST_PROP(LocalGrid, clearanceGradientMatchesFiniteDifferences, ()) {
  LocalGrid grid = makeGrid();
  auto pts = *genPoints(30);
  pts.push_back(Vec3(0.7, 0.1, 0.0));
  RC_ASSERT(grid.build(scene::frameAt(Vec3::Zero(), pts)).ok());
  grid.computeDistanceField();
  const double r = grid.config().resolution;
  const Vec3 origin = grid.window().min() - Vec3::Constant(grid.vehicleRadius() + r);
  for (int q = 0; q < 20; ++q) {
    const Vec3 p = genPositionIn(grid.window());
    // The field is trilinear between cell centres: skip points within 1e-4 cells of a centre plane.
    const Vec3 frac =
        ((p - origin) / r - Vec3::Constant(0.5)).array() - ((p - origin) / r - Vec3::Constant(0.5)).array().floor();
    if ((frac.array() < 1e-4).any() || (frac.array() > 1 - 1e-4).any()) continue;
    Vec3 g;
    grid.clearance(p, &g);
    for (int d = 0; d < 3; ++d) {
      const Vec3 h = 1e-7 * Vec3::Unit(d);
      const double num = (grid.clearance(p + h, nullptr) - grid.clearance(p - h, nullptr)) / 2e-7;
      RC_ASSERT(std::abs(num - g[d]) < 1e-5 * (1.0 + std::abs(g[d])));
    }
  }
}

// spec: LOCAL-1
RC_GTEST_PROP(LocalGrid, holdsOnlyTheLastFrameInConstantMemory, ()) {
  LocalGrid grid = makeGrid();
  const std::size_t bytes = grid.bytes();
  const auto first = *genPoints(60);
  const Vec3 moved(*rc::gen::inRange(-300, 300) / 100.0, *rc::gen::inRange(-300, 300) / 100.0, 0.0);
  RC_ASSERT(grid.build(scene::frameAt(Vec3::Zero(), first)).ok());
  RC_ASSERT(grid.bytes() == bytes);
  RC_ASSERT(grid.stats().points_used == first.size());
  RC_ASSERT(grid.build(scene::frameAt(moved, {})).ok());
  RC_ASSERT(grid.bytes() == bytes);
  RC_ASSERT(grid.stats().occupied_cells == 0u);
  RC_ASSERT(grid.clearanceBound(moved) > 0.4);
  RC_ASSERT(grid.inside(moved));
}

// spec: LOCAL-1
TEST(LocalGrid, windowIsClippedToTheFlightBounds) {
  LocalGrid grid = makeGrid(6.0, 3.0);
  const Eigen::AlignedBox3d bounds(Vec3(0, 0, 0), Vec3(10, 10, 2.5));
  ASSERT_TRUE(grid.build(scene::frameAt(Vec3(0.6, 9.5, 1.0), {}), bounds).ok());
  EXPECT_TRUE(bounds.contains(grid.window()));
  EXPECT_TRUE(grid.inside(Vec3(0.6, 9.5, 1.0)));
  EXPECT_FALSE(grid.free(Vec3(-0.1, 9.5, 1.0)));
  EXPECT_FALSE(grid.free(Vec3(0.6, 10.1, 1.0)));
  EXPECT_EQ(grid.build(scene::frameAt(Vec3(-1, 5, 1), {}), bounds).error().where, "local_grid.bounds");
}

// spec: LOCAL-1
TEST(LocalGrid, windowReachesHalfACellFromTheFlightBoundsAndSeesBeyondThem) {
  // A body 0.2 m from the west face, as a brake along it can leave it: inside the usable window, which stops
  // boundsMargin() from the bounds, and a wall 0.12 m beyond the face is seen from there.
  LocalGrid grid = makeGrid(6.0, 3.0);
  const Eigen::AlignedBox3d bounds(Vec3(0, 0, 0), Vec3(10, 10, 2.5));
  const Vec3 body(0.2, 5.0, 1.25);
  ASSERT_TRUE(grid.build(scene::frameAt(body, {}), bounds).ok());
  EXPECT_TRUE(grid.inside(body));
  EXPECT_NEAR(grid.window().min().x(), 0.05, 1e-9);
  EXPECT_NEAR(grid.window().min().z(), 0.05, 1e-9);
  EXPECT_NEAR(grid.window().max().z(), 2.45, 1e-9);
  EXPECT_FALSE(grid.inside(Vec3(0.04, 5.0, 1.25)));
  EXPECT_GT(grid.clearanceBound(body), 0.4);
  std::vector<Vec3> wall;
  scene::addWallX(wall, -0.12, 4.0, 6.0, 0.75, 1.75);
  ASSERT_TRUE(grid.build(scene::frameAt(body, wall), bounds).ok());
  EXPECT_TRUE(grid.inside(body));
  EXPECT_LT(grid.clearanceBound(body), 0.33);
  EXPECT_FALSE(grid.free(Vec3(0.1, 5.0, 1.25)));
}

// spec: LOCAL-1
TEST(LocalGrid, badPointsAreCountedNotUsed) {
  LocalGrid grid = makeGrid();
  Frame f = scene::frameAt(Vec3::Zero(), {Vec3(0.5, 0, 0), Vec3(40, 0, 0)});
  f.points_B.push_back(Point3f(NAN, 0, 0));
  f.points_B.push_back(Point3f(INFINITY, 0, 0));
  ASSERT_TRUE(grid.build(f).ok());
  EXPECT_EQ(grid.stats().points_used, 1u);
  EXPECT_EQ(grid.stats().points_outside, 1u);
  EXPECT_EQ(grid.stats().points_non_finite, 2u);
  EXPECT_EQ(grid.stats().occupied_cells, 1u);
  Frame bad = f;
  bad.T_W_B.translation().x() = NAN;
  EXPECT_EQ(grid.build(bad).error().where, "frame.T_W_B");
}

// spec: LOCAL-1
TEST(LocalGrid, aLonePointIsAnOutlierAClusterAnObstacle) {
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}, 0.15).value();
  std::vector<Vec3> pts{Vec3(0.3, 0, 0), Vec3(-1, 0.5, 0.2), Vec3(-1.03, 0.52, 0.2)};
  ASSERT_TRUE(grid.build(scene::frameAt(Vec3::Zero(), pts)).ok());
  EXPECT_EQ(grid.stats().cells_unsupported, 1u);
  EXPECT_TRUE(grid.free(Vec3::Zero()));
  EXPECT_FALSE(grid.free(Vec3(-1, 0.5, 0.2)));
  EXPECT_GE(grid.stats().occupied_cells, 1u);
  // Near the body a handful of points is not enough; a surface is.
  std::vector<Vec3> near;
  scene::addCluster(near, Vec3(0.2, 0, 0));
  ASSERT_TRUE(grid.build(scene::frameAt(Vec3::Zero(), near)).ok());
  EXPECT_EQ(grid.stats().occupied_cells, 0u);
  scene::addPatch(near, Vec3(0.1, 0, 0));
  ASSERT_TRUE(grid.build(scene::frameAt(Vec3::Zero(), near)).ok());
  EXPECT_FALSE(grid.free(Vec3::Zero()));
}

// spec: LOCAL-1
TEST(LocalGrid, configIsValidated) {
  LocalGridConfig c;
  c.resolution = 0;
  EXPECT_EQ(LocalGrid::create(c, 0.15).error().where, "local_grid.resolution");
  c = LocalGridConfig{};
  c.size_z = 0.2;
  EXPECT_EQ(LocalGrid::create(c, 0.15).error().where, "local_grid.size_z");
  c = LocalGridConfig{};
  c.min_support = 0;
  EXPECT_EQ(LocalGrid::create(c, 0.15).error().where, "local_grid.min_support");
  c = LocalGridConfig{};
  EXPECT_EQ(LocalGrid::create(c, -1).error().where, "vehicle.radius");
  c.bound_range_m = 0.2;  // less than the radius and a cell
  EXPECT_EQ(LocalGrid::create(c, 0.15).error().where, "local_grid.bound_range_m");
  EXPECT_EQ(LocalGrid::create(LocalGridConfig{}, 0.15).value().bytes(),
            LocalGrid::create(LocalGridConfig{}, 0.15).value().bytes());
}
