// Tests of sim/coverage.h: reachable volume by flood fill, coverage from a sensor sweep.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/sim/builtin_worlds.h"
#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/sensor.h"
#include "omnitopo/sim/vehicle.h"
#include "property_tests/sim/test_util.h"

namespace omnitopo::sim {
namespace {

/// Two 2 x 2 x 2 m rooms side by side, joined by a square window of the given width in the wall at x = 2.
World twoRooms(double gap) {
  World w = test::closedRoom(Vec3(4.2, 2, 2));
  const double lo = 1.0 - 0.5 * gap, hi = 1.0 + 0.5 * gap;
  const Vec3 a(2.0, -0.1, -0.1), b(2.2, 2.1, 2.1);
  w.boxes.push_back(Box{a, Vec3(b.x(), lo, b.z())});
  w.boxes.push_back(Box{Vec3(a.x(), hi, a.z()), b});
  w.boxes.push_back(Box{Vec3(a.x(), lo, a.z()), Vec3(b.x(), hi, lo)});
  w.boxes.push_back(Box{Vec3(a.x(), lo, hi), Vec3(b.x(), hi, b.z())});
  w.start = Vec3(1.0, 1.0, 1.0);
  return w;
}

std::size_t reachableOnFarSide(const GroundTruth& gt, const ReachableSet& r) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < gt.cellCount(); ++i)
    if (r.volume.test(i) && gt.cellCenter(gt.cellAt(i)).x() > 2.3) ++n;
  return n;
}

// spec: SIM-6
TEST(SimCoverage, floodFillDoesNotPassAGapNarrowerThanTheVehicle) {
  for (const double gap : {0.2, 0.3}) {  // the window keeps 2 free cells (0.2 m); the body needs 0.3 m
    const World w = twoRooms(gap);
    const GroundTruth gt = GroundTruth::build(w).value();
    const ReachableSet r = computeReachable(gt, w.start, 0.15).value();
    EXPECT_EQ(reachableOnFarSide(gt, r), 0u) << "gap " << gap;
    EXPECT_GT(r.volume.count(), 0u);
  }
  const World w = twoRooms(0.6);
  const GroundTruth gt = GroundTruth::build(w).value();
  const ReachableSet r = computeReachable(gt, w.start, 0.15).value();
  EXPECT_GT(reachableOnFarSide(gt, r), 1000u);
  // A thinner vehicle passes the 0.3 m window.
  const World narrow = twoRooms(0.3);
  const GroundTruth gn = GroundTruth::build(narrow).value();
  EXPECT_GT(reachableOnFarSide(gn, computeReachable(gn, narrow.start, 0.05).value()), 1000u);
}

// spec: SIM-6
RC_GTEST_PROP(SimCoverage, reachableIsFreeInsideBoundsAndHoldsTheBody, ()) {
  World w = test::closedRoom(Vec3(3, 3, 2));
  const int n = *rc::gen::inRange(0, 6);
  for (int i = 0; i < n; ++i) {
    const Vec3 c(*rc::gen::inRange(0, 300) * 0.01, *rc::gen::inRange(0, 300) * 0.01, *rc::gen::inRange(0, 200) * 0.01);
    const Vec3 h(*rc::gen::inRange(5, 60) * 0.01, *rc::gen::inRange(5, 60) * 0.01, *rc::gen::inRange(5, 60) * 0.01);
    w.boxes.push_back(Box{c - h, c + h});
  }
  // Exactly 0.5 m clear: the grid may inflate a box by up to a cell diagonal (0.17 m), and the radius below
  // reaches 0.29 m, so the start is always free on the grid too.
  if (!checkStartClear(w, 0.5).ok()) RC_DISCARD("start blocked");
  const GroundTruth gt = GroundTruth::build(w).value();
  const double radius = *rc::gen::inRange(5, 30) * 0.01;
  const ReachableSet r = computeReachable(gt, w.start, radius).value();
  for (std::size_t i = 0; i < gt.cellCount(); ++i) {
    const Vec3 c = gt.cellCenter(gt.cellAt(i));
    const bool in_bounds = (c.array() >= w.bounds.min.array()).all() && (c.array() <= w.bounds.max.array()).all();
    if (r.centres.test(i)) RC_ASSERT(gt.isSphereFree(c, radius) && r.volume.test(i));
    if (r.volume.test(i)) RC_ASSERT(!gt.occupiedIndex(i) && in_bounds);
  }
  RC_ASSERT(r.centres.test(gt.index(gt.cellOf(w.start))) || gt.isSphereFree(w.start, radius));
}

// spec: SIM-6
TEST(SimCoverage, sweepOfAClosedRoomCoversNearlyAll) {
  const World w = test::closedRoom(Vec3(4, 4, 2));
  const GroundTruth gt = GroundTruth::build(w).value();
  CoverageTracker tracker(gt, computeReachable(gt, w.start, 0.15).value());
  EXPECT_EQ(tracker.coverage(), 0.0);
  SensorConfig cfg;
  DepthSensor sensor(cfg);
  const Vec3 stops[] = {{1, 1, 1}, {3, 1, 1}, {3, 3, 1}, {1, 3, 1}, {2, 2, 1}};
  for (const Vec3& p : stops) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = p;
    sensor.capture(gt, T, 0.0, &tracker);
  }
  std::printf("[ sim ] closed 4 x 4 x 2 m room, 5 stops: coverage %.4f, explored %.2f of %.2f m^3 reachable\n",
              tracker.coverage(), tracker.exploredVolumeM3(), tracker.reachableVolumeM3());
  EXPECT_GT(tracker.coverage(), 0.97);
  EXPECT_LE(tracker.coverage(), 1.0);
  EXPECT_LE(tracker.observedReachableCount(), tracker.observedCount());
  EXPECT_NEAR(tracker.reachableVolumeM3(), 4.0 * 4.0 * 2.0, 4.0);  // minus a thin shell along the walls
  // Observing with the tracker's own rays gives the same sets.
  CoverageTracker again(gt, computeReachable(gt, w.start, 0.15).value());
  for (const Vec3& p : stops) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = p;
    again.observeRays(T, sensor.directionsB(), cfg.d_max);
  }
  EXPECT_EQ(again.observedReachableCount(), tracker.observedReachableCount());
  EXPECT_GE(tracker.memoryBytes(), gt.cellCount() * 3 / 8);
  // A fat vehicle cannot reach the room's edges: the rays cross them, coverage does not count them.
  CoverageTracker fat(gt, computeReachable(gt, w.start, 0.3).value());
  for (const Vec3& p : stops) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = p;
    fat.observeRays(T, sensor.directionsB(), cfg.d_max);
  }
  std::size_t both = 0;
  for (std::size_t i = 0; i < gt.cellCount(); ++i) both += fat.observed().test(i) && fat.reachable().volume.test(i);
  EXPECT_EQ(fat.observedReachableCount(), both);
  EXPECT_GT(fat.observedCount(), both);
  EXPECT_LE(fat.coverage(), 1.0);
  EXPECT_GT(fat.coverage(), 0.97);
}

// spec: SIM-6 SIM-4 SIM-5
TEST(SimCoverage, scriptedFlightThroughTheCorridorWorld) {
  // The loop the explorer will run, with a fixed path: move at 1 m/s, one frame every 0.1 s.
  const World w = makeBuiltinWorld("corridor", 1).value();
  const GroundTruth gt = GroundTruth::build(w).value();
  CoverageTracker tracker(gt, computeReachable(gt, w.start, 0.15).value());
  const SensorConfig cfg;
  DepthSensor sensor(cfg);
  Vehicle vehicle(VehicleConfig{}, w.start);
  const Vec3 waypoints[] = {{3.5, 1.0, 1.2}, {3.5, 3.0, 1.2}, {3.5, 1.0, 1.2}, {7.8, 1.0, 1.2}, {7.8, 3.0, 1.2}};
  double t = 0.0;
  std::size_t frames = 0;
  for (const Vec3& goal : waypoints) {
    while ((goal - vehicle.position()).norm() > 1e-9) {
      const Vec3 step = goal - vehicle.position();
      const Vec3 next = step.norm() <= 0.1 ? goal : Vec3(vehicle.position() + 0.1 * step.normalized());
      ASSERT_FALSE(vehicle.moveTo(gt, next).collision);
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = vehicle.position();
      sensor.capture(gt, T, t, &tracker);
      t += cfg.periodS();
      ++frames;
    }
  }
  std::printf(
      "[ sim ] corridor world, scripted %.1f m in %zu frames: coverage %.4f (%.2f of %.2f m^3), "
      "min clearance %.2f m\n",
      vehicle.pathLength(), frames, tracker.coverage(), tracker.exploredVolumeM3(), tracker.reachableVolumeM3(),
      vehicle.minClearance());
  EXPECT_EQ(vehicle.collisions(), 0u);
  EXPECT_GT(tracker.coverage(), 0.95);
}

// spec: SIM-6
TEST(SimCoverage, startNotFreeIsAnError) {
  const World w = test::closedRoom(Vec3(4, 4, 2));
  const GroundTruth gt = GroundTruth::build(w).value();
  const Result<ReachableSet> r = computeReachable(gt, Vec3(0.1, 2, 1), 0.15);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "start");
  EXPECT_NE(r.error().message.find("not free"), std::string::npos);
}

}  // namespace
}  // namespace omnitopo::sim
