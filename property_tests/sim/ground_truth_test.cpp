// Tests of sim/ground_truth.h: fast code against simple code (ray casting against a fine-step marcher,
// the distance field and the sphere test against brute force), and rasterisation of the data folder's worlds.

#include <chrono>

#include <limits>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/ground_truth.h"
#include "omnitopo/sim/world_yaml.h"
#include "property_tests/sim/test_util.h"

namespace omnitopo::sim {
namespace {

/// A random small grid: dims 3..12 per axis, resolution 0.1..0.5, about fill % occupied.
GroundTruth randomGrid() {
  const Cell dims(*rc::gen::inRange(3, 13), *rc::gen::inRange(3, 13), *rc::gen::inRange(3, 13));
  const double res = *rc::gen::inRange(1, 6) * 0.1;
  const int fill = *rc::gen::inRange(0, 30);
  const std::size_t n = static_cast<std::size_t>(dims.prod());
  std::vector<bool> occ(n);
  for (std::size_t i = 0; i < n; ++i) occ[i] = *rc::gen::inRange(0, 100) < fill;
  const Vec3 origin(-0.3, 0.2, -1.0);
  const Box bounds{origin, origin + dims.cast<double>() * res};
  return GroundTruth::fromOccupancy(origin, res, dims, occ, bounds).value();
}

Vec3 randomPointIn(const GroundTruth& gt, double slack) {
  Vec3 p;
  for (int k = 0; k < 3; ++k) {
    const double extent = gt.dims()[k] * gt.resolution();
    p[k] = gt.origin()[k] - slack + *rc::gen::inRange(0, 10001) * 1e-4 * (extent + 2 * slack);
  }
  return p;
}

Vec3 randomUnit() {
  for (;;) {
    const Vec3 d(*rc::gen::inRange(-1000, 1001), *rc::gen::inRange(-1000, 1001), *rc::gen::inRange(-1000, 1001));
    if (d.norm() > 100) return d.normalized();
  }
}

/// Length of the ray's chord through cell i (how deep a hit can hide from a stepping marcher).
double chordThroughCell(const GroundTruth& gt, std::size_t i, const Vec3& o, const Vec3& d) {
  const Vec3 lo = gt.origin() + gt.cellAt(i).cast<double>() * gt.resolution();
  const Vec3 hi = lo + Vec3::Constant(gt.resolution());
  double t0 = -1e300, t1 = 1e300;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) continue;
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return std::max(0.0, t1 - t0);
}

// spec: SIM-3
RC_GTEST_PROP(SimGroundTruth, rayCastAgreesWithFineStepMarcher, ()) {
  const GroundTruth gt = randomGrid();
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 o = randomPointIn(gt, 0.5);
    const Vec3 d = randomUnit();
    const double max_range = *rc::gen::inRange(0, 60) * 0.1;
    std::vector<std::size_t> visited;
    const RayHit hit = gt.traverse(o, d, max_range, [&](std::size_t i) { visited.push_back(i); });
    const double step = gt.resolution() * 1e-3;
    std::optional<double> march;
    std::size_t march_cell = 0;
    for (double t = 0.0; t <= max_range; t += step)
      if (gt.occupiedAt(o + t * d)) {
        march = t;
        march_cell = gt.index(gt.cellOf(o + t * d));
        break;
      }
    if (march) {
      RC_ASSERT(hit.hit);
      RC_ASSERT(hit.range <= *march + 1e-9);
      // Earlier than the marcher only by grazing a cell the marcher stepped over.
      if (hit.cell != march_cell)
        RC_ASSERT(chordThroughCell(gt, hit.cell, o, d) <= 2 * step);
      else
        RC_ASSERT(std::abs(hit.range - *march) <= 2 * step);
    } else if (hit.hit) {
      RC_ASSERT(chordThroughCell(gt, hit.cell, o, d) <= 2 * step || max_range - hit.range <= 2 * step);
    }
    RC_ASSERT(hit.range <= max_range);
    for (std::size_t i : visited) RC_ASSERT(!gt.occupiedIndex(i));
  }
}

// spec: SIM-8
RC_GTEST_PROP(SimGroundTruth, distanceFieldIsExactUpToTheCap, ()) {
  const GroundTruth gt = randomGrid();
  std::vector<std::size_t> occupied;
  for (std::size_t i = 0; i < gt.cellCount(); ++i)
    if (gt.occupiedIndex(i)) occupied.push_back(i);
  for (std::size_t i = 0; i < gt.cellCount(); ++i) {
    int best = 255;
    for (std::size_t j : occupied)
      best = std::min<int>(best, static_cast<int>((gt.cellAt(i) - gt.cellAt(j)).squaredNorm()));
    RC_ASSERT(static_cast<int>(gt.squaredCellDistance(i)) == best);
  }
}

// spec: SIM-4
RC_GTEST_PROP(SimGroundTruth, sphereTestAgreesWithBruteForce, ()) {
  const GroundTruth gt = randomGrid();
  for (int trial = 0; trial < 30; ++trial) {
    const Vec3 p = randomPointIn(gt, 0.3);
    const double r = *rc::gen::inRange(0, 40) * 0.02;
    bool free = true;
    double nearest_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < gt.cellCount(); ++i) {
      if (!gt.occupiedIndex(i)) continue;
      const Vec3 lo = gt.origin() + gt.cellAt(i).cast<double>() * gt.resolution();
      const Vec3 nearest = p.cwiseMax(lo).cwiseMin(lo + Vec3::Constant(gt.resolution()));
      nearest_distance = std::min(nearest_distance, (nearest - p).norm());
      if ((nearest - p).norm() < r || (r == 0.0 && (nearest - p).norm() == 0.0 && gt.occupiedAt(p))) free = false;
    }
    if (gt.occupiedAt(p)) free = false;
    // A sphere that touches a cell within rounding is on the boundary of both answers: not a disagreement.
    if (std::abs(nearest_distance - r) < 1e-9) continue;
    RC_ASSERT(gt.isSphereFree(p, r) == free);
    const Cell c = gt.cellOf(p);
    if (gt.inGrid(c)) RC_ASSERT(gt.isSphereFreeAtCell(c, r) == gt.isSphereFree(gt.cellCenter(c), r));
  }
}

// spec: SIM-1 SIM-3
TEST(SimGroundTruth, primitivesRasteriseWhereTheyAre) {
  World w;
  w.bounds = Box{Vec3::Zero(), Vec3(4, 4, 2)};
  w.start = Vec3(0.5, 0.5, 1.0);
  w.boxes.push_back(Box{Vec3(2.03, 1.0, 0.0), Vec3(2.09, 3.0, 2.0)});  // thinner than a cell: still a wall
  w.cylinders.push_back(Cylinder{{1.0, 3.0}, 0.3, 0.0, 2.0});
  w.triangles_W.push_back(
      Triangle{{Point3f(3.0f, 0.25f, 0.2f), Point3f(3.9f, 0.25f, 0.2f), Point3f(3.0f, 0.25f, 1.9f)}});
  w.points_W.push_back(Point3f(0.55f, 3.55f, 1.55f));
  const GroundTruth gt = GroundTruth::build(w).value();
  EXPECT_TRUE(gt.occupiedAt(Vec3(2.05, 2.0, 1.0)));
  EXPECT_FALSE(gt.occupiedAt(Vec3(1.95, 2.0, 1.0)));
  EXPECT_FALSE(gt.occupiedAt(Vec3(2.15, 2.0, 1.0)));
  const RayHit wall = gt.castRay(Vec3(0.5, 2.0, 1.0), Vec3::UnitX(), 5.0);
  ASSERT_TRUE(wall.hit);
  EXPECT_NEAR(wall.range, 1.5, 1e-9);  // the wall's cell starts at x = 2.0
  EXPECT_TRUE(gt.occupiedAt(Vec3(1.0, 3.0, 1.0)));
  EXPECT_TRUE(gt.occupiedAt(Vec3(1.25, 3.0, 1.0)));
  EXPECT_FALSE(gt.occupiedAt(Vec3(1.45, 3.0, 1.0)));
  EXPECT_TRUE(gt.occupiedAt(Vec3(3.2, 0.25, 0.5)));
  EXPECT_FALSE(gt.occupiedAt(Vec3(3.2, 0.35, 0.5)));
  EXPECT_FALSE(gt.occupiedAt(Vec3(3.2, 0.15, 0.5)));
  EXPECT_TRUE(gt.occupiedAt(Vec3(0.51, 3.51, 1.51)));
  EXPECT_EQ(gt.memoryBytes(), gt.cellCount());
  EXPECT_NEAR(gt.distance(Vec3(1.55, 1.55, 1.05)), 0.5, 1e-9);
}

// spec: SIM-1
TEST(SimGroundTruth, dataWorldsBuildAndStartIsFree) {
  for (const char* f : {"darpa_tunnel.yaml", "pillar.yaml", "cmu_forest_50.yaml", "maze_6x6.yaml", "rooms.yaml"}) {
    SCOPED_TRACE(f);
    const World w = loadWorld(test::dataWorld(f)).value();
    const auto t0 = std::chrono::steady_clock::now();
    const Result<GroundTruth> gt = GroundTruth::build(w);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(gt.ok()) << gt.error().describe();
    EXPECT_TRUE(gt.value().isSphereFree(w.start, 0.15));
    std::printf("[ sim ] %s: %d x %d x %d cells, %zu bytes, built in %.0f ms\n", f, gt.value().dims().x(),
                gt.value().dims().y(), gt.value().dims().z(), gt.value().memoryBytes(), ms);
  }
}

// spec: SIM-1 SIM-6
TEST(SimGroundTruth, pointRadiusSealsTheSparseTunnelCloud) {
  // darpa_tunnel.pcd is a sparse surface: with one cell per point the flood fill leaks out of the tunnel into
  // the rest of the box; marking the cells within 0.1 m of each point seals it.
  const World w = loadWorld(test::dataWorld("darpa_tunnel.yaml")).value();
  const double box = (w.bounds.max - w.bounds.min).prod();
  GroundTruthConfig sealed;
  sealed.point_radius = 0.1;
  double volume[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const GroundTruth gt = GroundTruth::build(w, k == 0 ? GroundTruthConfig{} : sealed).value();
    volume[k] = static_cast<double>(computeReachable(gt, w.start, 0.15).value().volume.count()) * 1e-3;
  }
  std::printf("[ sim ] darpa_tunnel reachable: %.0f m^3 with point_radius 0, %.0f m^3 with 0.1 m (box %.0f m^3)\n",
              volume[0], volume[1], box);
  EXPECT_GT(volume[0], 0.8 * box);
  EXPECT_LT(volume[1], 0.3 * box);
  EXPECT_GT(volume[1], 0.1 * box);
}

// spec: SIM-1
TEST(SimGroundTruth, badConfigAndTooLargeGridsAreErrors) {
  World w = test::closedRoom(Vec3(2, 2, 2));
  GroundTruthConfig cfg;
  cfg.resolution = 0.0;
  EXPECT_EQ(GroundTruth::build(w, cfg).error().where, "resolution");
  cfg = GroundTruthConfig{};
  cfg.margin = -1.0;
  EXPECT_EQ(GroundTruth::build(w, cfg).error().where, "margin");
  cfg = GroundTruthConfig{};
  cfg.point_radius = -0.1;
  EXPECT_EQ(GroundTruth::build(w, cfg).error().where, "point_radius");
  cfg = GroundTruthConfig{};
  cfg.max_cells = 1000;
  EXPECT_FALSE(GroundTruth::build(w, cfg).ok());
}

}  // namespace
}  // namespace omnitopo::sim
