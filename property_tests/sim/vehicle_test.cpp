// Tests of sim/vehicle.h: straight motions are checked and collisions are reported.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/sim/vehicle.h"
#include "property_tests/sim/test_util.h"

namespace omnitopo::sim {
namespace {

const GroundTruth& roomWithWall() {
  static const GroundTruth gt = [] {
    World w = test::closedRoom(Vec3(6, 4, 2));
    w.boxes.push_back(Box{Vec3(3.0, 0.0, 0.0), Vec3(3.1, 4.0, 2.0)});  // one-cell wall across the room at x = 3
    return GroundTruth::build(w).value();
  }();
  return gt;
}

// spec: SIM-4
TEST(SimVehicle, segmentThroughAWallReportsTheFirstCollision) {
  const GroundTruth& gt = roomWithWall();
  const SegmentCheck c = checkSegment(gt, Vec3(1, 2, 1), Vec3(5, 2, 1), 0.15);
  ASSERT_TRUE(c.collision);
  EXPECT_NEAR(c.first_collision.x(), 2.85, 0.5 * gt.resolution() + 1e-9);
  EXPECT_LT(c.last_free.x(), c.first_collision.x());
  EXPECT_TRUE(gt.isSphereFree(c.last_free, 0.15));
  EXPECT_FALSE(gt.isSphereFree(c.first_collision, 0.15));
  const SegmentCheck ok = checkSegment(gt, Vec3(1, 2, 1), Vec3(2.5, 3, 1.2), 0.15);
  EXPECT_FALSE(ok.collision);
  EXPECT_NEAR(ok.min_clearance, 0.5, 0.1);
}

// spec: SIM-4
RC_GTEST_PROP(SimVehicle, everySampleBeforeTheCollisionIsFree, ()) {
  const GroundTruth& gt = roomWithWall();
  auto point = [] {
    return Vec3(*rc::gen::inRange(20, 580) * 0.01, *rc::gen::inRange(20, 380) * 0.01,
                *rc::gen::inRange(20, 180) * 0.01);
  };
  Vec3 a = point(), b = point();
  if (*rc::gen::arbitrary<bool>()) {  // half the segments cross the wall at x = 3
    a.x() = *rc::gen::inRange(20, 290) * 0.01;
    b.x() = *rc::gen::inRange(330, 580) * 0.01;
  }
  const bool thin = *rc::gen::arbitrary<bool>();  // thin vehicles are the ones a coarse sampling lets through
  const double r = *rc::gen::inRange(0, thin ? 10 : 30) * 0.01;
  const SegmentCheck c = checkSegment(gt, a, b, r);
  // Reference: fine sampling at a tenth of the resolution.
  const double len = (b - a).norm();
  const int n = static_cast<int>(std::ceil(len / (0.1 * gt.resolution())));
  bool fine_collision = false;
  for (int i = 0; i <= n && !fine_collision; ++i)
    fine_collision = !gt.isSphereFree(a + (n ? double(i) / n : 1.0) * (b - a), r);
  if (c.collision) {
    RC_ASSERT(fine_collision);
    RC_ASSERT(!gt.isSphereFree(c.first_collision, r));
  }
  // Sampling at half the resolution misses at most a graze: a fine sample that is not free even for the
  // radius r - resolution/4 has a sample within resolution/4 whose full sphere is not free.
  const double shrunk = r - 0.25 * gt.resolution();
  if (shrunk > 0.0) {
    bool deep = false;
    for (int i = 0; i <= n && !deep; ++i) deep = !gt.isSphereFree(a + (n ? double(i) / n : 1.0) * (b - a), shrunk);
    if (deep) RC_ASSERT(c.collision);
  }
}

// spec: SIM-4
TEST(SimVehicle, vehicleStopsAtTheWallAndCountsTheCollision) {
  const GroundTruth& gt = roomWithWall();
  Vehicle v(VehicleConfig{}, Vec3(1, 2, 1));
  EXPECT_FALSE(v.moveTo(gt, Vec3(2, 2, 1)).collision);
  EXPECT_EQ(v.collisions(), 0u);
  EXPECT_NEAR(v.pathLength(), 1.0, 1e-12);
  const SegmentCheck c = v.moveTo(gt, Vec3(5, 2, 1));
  EXPECT_TRUE(c.collision);
  EXPECT_EQ(v.collisions(), 1u);
  ASSERT_TRUE(v.firstCollision().has_value());
  EXPECT_LT(v.position().x(), 2.9);
  EXPECT_TRUE(gt.isSphereFree(v.position(), 0.15));
  VehicleConfig bad;
  bad.radius = -1;
  EXPECT_EQ(bad.validate().error().where, "radius");
}

}  // namespace
}  // namespace omnitopo::sim
