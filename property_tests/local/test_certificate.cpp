// The certificate rejects every generated violation of a limit and accepts what meets them (spec/local.md
// LOCAL-4).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "omnitopo/planner/local/certificate.h"
#include "scenes.h"

using namespace omnitopo;
using namespace omnitopo::planner;

namespace {

LocalGrid gridWith(const std::vector<Vec3>& pts_W) {
  LocalGridConfig cfg;
  cfg.min_support = 1;
  cfg.near_support_m2 = 0.0;  // single points are obstacles here
  LocalGrid grid = LocalGrid::create(cfg, 0.15).value();
  EXPECT_TRUE(grid.build(scene::frameAt(Vec3::Zero(), pts_W)).ok());
  return grid;
}

// A straight rest-to-rest flight from the origin, 1-2.5 m long, in a random horizontal direction.
Vec3 genEnd() {
  const double yaw = *rc::gen::inRange(0, 628) / 100.0, L = *rc::gen::inRange(100, 250) / 100.0;
  return L * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
}

const CertificateConfig kLimits{2.0, 2.0, 0.01};

}  // namespace

// spec: LOCAL-4
RC_GTEST_PROP(Certificate, acceptsAFlightWithinEveryLimit, ()) {
  const LocalGrid grid = gridWith({});
  const double v = *rc::gen::inRange(50, 200) / 100.0, a = *rc::gen::inRange(50, 200) / 100.0;
  const Trajectory t = Trajectory::restToRest({Vec3::Zero(), genEnd()}, 1.0, v, a).value();
  const Certificate c = certify(t, grid, kLimits, 1.0);
  RC_ASSERT(c.ok);
  RC_ASSERT(c.max_speed <= v * (1 + 1e-9));
  RC_ASSERT(c.max_acc <= a * (1 + 1e-9));
  RC_ASSERT(c.samples >= static_cast<std::size_t>((t.endTime() - 1.0) / 0.01));
}

// spec: LOCAL-4
RC_GTEST_PROP(Certificate, rejectsTooFast, ()) {
  const LocalGrid grid = gridWith({});
  const double over = 1.0 + *rc::gen::inRange(1, 100) / 100.0;
  // Long enough to reach the speed: 2.5 m at up to 4 m/s needs a ≥ v²/L.
  const Vec3 end = genEnd().normalized() * 2.5;
  const Trajectory t = Trajectory::restToRest({Vec3::Zero(), end}, 0.0, 2.0 * over, 2.0 * over * over * 1.6).value();
  const Certificate c = certify(t, grid, CertificateConfig{2.0, 100.0, 0.01}, 0.0);
  RC_ASSERT(!c.ok);
  RC_ASSERT(c.max_speed > 2.0);
}

// spec: LOCAL-4
RC_GTEST_PROP(Certificate, rejectsTooMuchAcceleration, ()) {
  const LocalGrid grid = gridWith({});
  const double over = 2.0 * (1.0 + *rc::gen::inRange(1, 100) / 100.0);
  // The violation is in the second part of the flight only.
  const Trajectory first = Trajectory::restToRest({Vec3::Zero(), Vec3(0.5, 0, 0)}, 0.0, 1.0, 1.0).value();
  const Trajectory second =
      Trajectory::restToRest({first.endPosition(), first.endPosition() + genEnd() * 0.4}, first.endTime(), 1.0, over)
          .value();
  const Certificate c = certify(first.then(second), grid, kLimits, 0.0);
  RC_ASSERT(!c.ok);
  RC_ASSERT(c.max_acc > 2.0);
  RC_ASSERT(certify(first, grid, kLimits, 0.0).ok);
}

// spec: LOCAL-4
RC_GTEST_PROP(Certificate, rejectsAFlightThroughAnObstacle, ()) {
  const Vec3 end = genEnd();
  const double where = *rc::gen::inRange(30, 90) / 100.0;
  const double off = *rc::gen::inRange(0, 14) / 100.0;  // the point is nearer than the 0.15 m radius
  const Vec3 side = Vec3(-end.y(), end.x(), 0).normalized();
  const LocalGrid grid = gridWith({where * end + off * side});
  const Trajectory t = Trajectory::restToRest({Vec3::Zero(), end}, 0.0, 1.0, 1.0).value();
  const Certificate c = certify(t, grid, kLimits, 0.0);
  RC_ASSERT(!c.ok);
  RC_ASSERT(c.min_clearance_m < grid.vehicleRadius());
}

// spec: LOCAL-4
RC_GTEST_PROP(Certificate, rejectsLeavingTheWindow, ()) {
  const LocalGrid grid = gridWith({});
  const double yaw = *rc::gen::inRange(0, 628) / 100.0;
  const Vec3 end = 4.0 * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
  const Trajectory t = Trajectory::restToRest({Vec3::Zero(), end}, 0.0, 1.0, 1.0).value();
  const Certificate c = certify(t, grid, kLimits, 0.0);
  RC_ASSERT(!c.ok);
  RC_ASSERT(!c.inside_window);
}

// spec: LOCAL-4
TEST(Certificate, checksOnlyFromTheGivenTime) {
  const LocalGrid grid = gridWith({Vec3(0.05, 0, 0)});
  const Trajectory t = Trajectory::restToRest({Vec3::Zero(), Vec3(2, 0, 0)}, 0.0, 1.0, 1.0).value();
  EXPECT_FALSE(certify(t, grid, kLimits, 0.0).ok);
  EXPECT_TRUE(certify(t, grid, kLimits, 1.5).ok);
  EXPECT_EQ(CertificateConfig({2.0, 2.0, 0.02}).validate().error().where, "certificate.sample_dt");
  EXPECT_EQ(CertificateConfig({0.0, 2.0, 0.01}).validate().error().where, "certificate.v_max");
}

// spec: LOCAL-4
RC_GTEST_PROP(Certificate, boundedSamplesGiveTheVerdictOfReadingEverySample, ()) {
  // Obstacle points scattered near a straight flight: some samples pass close, most do not.
  const Vec3 end = genEnd();
  std::vector<Vec3> pts;
  const int n = *rc::gen::inRange(0, 6);
  for (int i = 0; i < n; ++i) {
    const double along = *rc::gen::inRange(0, 100) / 100.0, off = *rc::gen::inRange(5, 60) / 100.0;
    const double up = *rc::gen::inRange(-30, 30) / 100.0;
    pts.push_back(along * end + off * Vec3(-end.y(), end.x(), 0).normalized() + Vec3(0, 0, up));
  }
  const LocalGrid grid = gridWith(pts);
  const Trajectory t = Trajectory::restToRest({Vec3::Zero(), end}, 0.0, 1.5, 2.0).value();
  CertificateConfig every = kLimits, bounded = kLimits;
  every.exact_clearance_m = 1e9;  // no bound reaches it: every sample is read
  bounded.exact_clearance_m = *rc::gen::inRange(0, 50) / 100.0;
  const Certificate all = certify(t, grid, every, 0.0), some = certify(t, grid, bounded, 0.0);
  RC_ASSERT(all.reads == all.samples);
  RC_ASSERT(some.samples == all.samples);
  RC_ASSERT(some.ok == all.ok);
  RC_ASSERT(some.min_clearance_m <= all.min_clearance_m);
  const double exact = std::max(bounded.exact_clearance_m, grid.vehicleRadius());
  if (all.min_clearance_m < exact)
    RC_ASSERT(some.min_clearance_m == all.min_clearance_m);
  else
    RC_ASSERT(some.min_clearance_m >= exact);
  // Far from every obstacle, at the radius's level, most samples are bounded, not read (the bound of a sample
  // read there reaches 0.26 m further; a level near bound_range_m leaves next to nothing to skip).
  if (pts.empty()) {
    CertificateConfig at_radius = kLimits;
    at_radius.exact_clearance_m = grid.vehicleRadius();
    const Certificate free = certify(t, grid, at_radius, 0.0);
    RC_ASSERT(free.ok);
    RC_ASSERT(free.reads * 4 < free.samples);
  }
}
