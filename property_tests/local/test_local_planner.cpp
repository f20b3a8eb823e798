// The local planner: what it returns is certified or reported failed with its fallback; bad input has defined
// behaviour; both backends (spec/local.md LOCAL-6, LOCAL-7).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "omnitopo/planner/local/local_planner.h"
#include "scenes.h"

using namespace omnitopo;
using namespace omnitopo::planner;

namespace {

double fakeClock() { return 0.0; }

LocalPlanner makePlanner(trajopt::Backend backend) {
  LocalPlannerConfig cfg;
  cfg.backend = backend;
  return LocalPlanner::create(cfg, VehicleLimits{}, &fakeClock).value();
}

Vec3 genVec(int range_cm, bool flat = false) {
  return Vec3(*rc::gen::inRange(-range_cm, range_cm), *rc::gen::inRange(-range_cm, range_cm),
              flat ? 0 : *rc::gen::inRange(-range_cm, range_cm) / 4) /
         100.0;
}

// The returned plan is what the certificate says, independently re-checked against the raw points.
void checkPlan(const LocalPlanner& lp, const LocalPlan& plan, const VehicleState& s, const std::vector<Vec3>& pts) {
  const VehicleLimits& limits = lp.limits();
  RC_ASSERT((plan.trajectory.position(s.t) - s.p).norm() < 1e-6);
  RC_ASSERT(plan.stats.failed == (plan.stats.fallback != Fallback::None));
  if (plan.stats.fallback == Fallback::Follower) RC_ASSERT(plan.certificate.ok);
  const Certificate again =
      certify(plan.trajectory, lp.grid(), CertificateConfig{limits.v_max, limits.a_max, 0.01}, s.t);
  RC_ASSERT(again.ok == plan.certificate.ok);
  if (!plan.certificate.ok) {
    RC_ASSERT(plan.stats.fallback == Fallback::Stop || plan.stats.fallback == Fallback::Escape);
    return;
  }
  RC_ASSERT((plan.trajectory.velocity(s.t) - s.v).norm() < 1e-6 || plan.stats.failed);
  RC_ASSERT(plan.trajectory.velocity(plan.trajectory.endTime() + 1e-9).norm() == 0.0);
  // Between the certificate's samples: every 2 ms, against the points themselves.
  for (double t = s.t; t <= plan.trajectory.endTime(); t += 0.002) {
    RC_ASSERT(plan.trajectory.velocity(t).norm() <= limits.v_max * (1 + 1e-6) + 2.0 * 0.01);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& x : pts) nearest = std::min(nearest, (x - plan.trajectory.position(t)).norm());
    RC_ASSERT(nearest >= limits.radius - 0.02);
  }
}

void plansAreCertifiedOrFailed(trajopt::Backend backend) {
  LocalPlanner lp = makePlanner(backend);
  const auto pts = *scene::genSpheres();
  VehicleState s;
  s.t = *rc::gen::inRange(0, 100) / 10.0;
  s.v = genVec(150, true);
  if (s.v.norm() > 1.8) s.v *= 1.8 / s.v.norm();
  s.a = genVec(100, true);
  std::vector<Vec3> guide{Vec3::Zero()};
  const int n = *rc::gen::inRange(1, 3);
  for (int k = 0; k < n; ++k) guide.push_back(genVec(500));
  const bool final_target = *rc::gen::arbitrary<bool>();
  const auto r = lp.plan(scene::frameAt(Vec3::Zero(), pts, 0.0, s.t), s, guide, final_target);
  RC_ASSERT(r.ok());
  checkPlan(lp, r.value(), s, pts);
  RC_TAG(r.value().stats.failed ? "failed" : (r.value().stats.used_rrt ? "rrt" : "straight"));
}

}  // namespace

// spec: LOCAL-6
RC_GTEST_PROP(LocalPlanner, nloptPlansAreCertifiedOrReportedFailed, ()) {
  plansAreCertifiedOrFailed(trajopt::Backend::NLopt);
}

// spec: LOCAL-6
RC_GTEST_PROP(LocalPlanner, ipoptPlansAreCertifiedOrReportedFailed, ()) {
  plansAreCertifiedOrFailed(trajopt::Backend::Ipopt);
}

// spec: LOCAL-6
RC_GTEST_PROP(LocalPlanner, sameInputsGiveTheSameTrajectory, ()) {
  const auto pts = *scene::genSpheres();
  const std::vector<Vec3> guide{Vec3::Zero(), genVec(400, true)};
  const Frame f = scene::frameAt(Vec3::Zero(), pts);
  LocalPlanner a = makePlanner(trajopt::Backend::NLopt), b = makePlanner(trajopt::Backend::NLopt);
  const LocalPlan pa = a.plan(f, VehicleState{}, guide, true).value();
  const LocalPlan pb = b.plan(f, VehicleState{}, guide, true).value();
  RC_ASSERT(pa.front_path == pb.front_path);
  RC_ASSERT(pa.trajectory.pieces().size() == pb.trajectory.pieces().size());
  for (std::size_t k = 0; k < pa.trajectory.pieces().size(); ++k)
    RC_ASSERT(pa.trajectory.pieces()[k].coeffs == pb.trajectory.pieces()[k].coeffs);
}

// spec: LOCAL-6
TEST(LocalPlanner, keepsACertifiedPlanWhileItStaysValid) {
  LocalPlanner lp = makePlanner(trajopt::Backend::NLopt);
  const std::vector<Vec3> guide{Vec3::Zero(), Vec3(2, 0, 0)};
  const LocalPlan first = lp.plan(scene::frameAt(Vec3::Zero(), {}), VehicleState{}, guide, true).value();
  ASSERT_TRUE(first.certificate.ok);
  ASSERT_FALSE(first.stats.fast_path);
  const double t = 0.5;
  const VehicleState s{t, first.trajectory.position(t), first.trajectory.velocity(t), first.trajectory.acceleration(t)};
  const LocalPlan second = lp.plan(scene::frameAt(s.p, {}, 0.0, t), s, guide, true).value();
  EXPECT_TRUE(second.stats.fast_path);
  EXPECT_TRUE(second.certificate.ok);
  // An obstacle on the kept trajectory: re-planned, not kept.
  std::vector<Vec3> ahead;
  scene::addCluster(ahead, first.trajectory.position(1.2));
  const LocalPlan third = lp.plan(scene::frameAt(s.p, ahead, 0.0, t), s, guide, true).value();
  EXPECT_FALSE(third.stats.fast_path);
}

// spec: LOCAL-7
TEST(LocalPlanner, emptyCloudFlatGuideAndOnePointGuide) {
  for (auto backend : {trajopt::Backend::NLopt, trajopt::Backend::Ipopt}) {
    LocalPlanner lp = makePlanner(backend);
    const Frame empty = scene::frameAt(Vec3(1, 1, 1), {});
    const VehicleState s{0.0, Vec3(1, 1, 1), Vec3::Zero(), Vec3::Zero()};
    const LocalPlan one = lp.plan(empty, s, {Vec3(2.5, 1, 1)}, true).value();
    EXPECT_TRUE(one.certificate.ok);
    EXPECT_FALSE(one.stats.failed);
    EXPECT_NEAR((one.trajectory.endPosition() - Vec3(2.5, 1, 1)).norm(), 0.0, 1e-6);
    // The guide is the vehicle's own position: it stays where it is.
    const LocalPlan here = lp.plan(empty, s, {s.p}, true).value();
    EXPECT_TRUE(here.certificate.ok);
    EXPECT_LT((here.trajectory.endPosition() - s.p).norm(), 1e-6);
  }
}

// spec: LOCAL-7
TEST(LocalPlanner, startInsideAnInflatedObstacleStopsAndReportsIt) {
  for (auto backend : {trajopt::Backend::NLopt, trajopt::Backend::Ipopt}) {
    LocalPlanner lp = makePlanner(backend);
    const VehicleState s{2.0, Vec3::Zero(), Vec3(1, 0, 0), Vec3::Zero()};
    std::vector<Vec3> at_vehicle;
    scene::addPatch(at_vehicle, Vec3(0.05, 0.05, 0));
    const LocalPlan p = lp.plan(scene::frameAt(Vec3::Zero(), at_vehicle), s, {Vec3(2, 0, 0)}, true).value();
    EXPECT_TRUE(p.stats.failed);
    EXPECT_EQ(p.stats.fallback, Fallback::Stop);
    EXPECT_FALSE(p.certificate.ok);
    EXPECT_NEAR(p.trajectory.endTime(), 2.5, 1e-9);  // braking from 1 m/s at 2 m/s²
    EXPECT_EQ(p.trajectory.velocity(3.0), Vec3::Zero());
  }
}

// spec: LOCAL-7
TEST(LocalPlanner, badInputIsAnError) {
  LocalPlanner lp = makePlanner(trajopt::Backend::NLopt);
  const Frame f = scene::frameAt(Vec3::Zero(), {});
  VehicleState s;
  EXPECT_EQ(lp.plan(f, s, {}, true).error().where, "local_planner.guide");
  EXPECT_EQ(lp.plan(f, s, {Vec3(1, 0, 0), Vec3(NAN, 0, 0)}, true).error().where, "local_planner.guide[1]");
  s.v.x() = INFINITY;
  EXPECT_EQ(lp.plan(f, s, {Vec3(1, 0, 0)}, true).error().where, "local_planner.state");
  Frame bad = f;
  bad.T_W_B.translation().y() = NAN;
  EXPECT_EQ(lp.plan(bad, VehicleState{}, {Vec3(1, 0, 0)}, true).error().where, "frame.T_W_B");
  LocalPlannerConfig c;
  c.clearance_hard_m = 0.1;
  EXPECT_EQ(c.validate(VehicleLimits{}).error().where, "local_planner.clearance_hard_m");
  c = LocalPlannerConfig{};
  c.front_end.window_edge_m = 0.3;  // no room to brake from 1.8 m/s before the window's face
  EXPECT_EQ(c.validate(VehicleLimits{}).error().where, "local_planner.front_end.window_edge_m");
  // The same window edge is room enough at a lower top speed: the limits are the vehicle's, passed in.
  EXPECT_TRUE(c.validate(VehicleLimits{0.5, 2.0, 0.15}).ok());
  c = LocalPlannerConfig{};
  c.limit_fraction = 1.5;
  EXPECT_EQ(c.validate(VehicleLimits{}).error().where, "local_planner.limit_fraction");
  EXPECT_EQ(LocalPlanner::create(LocalPlannerConfig{}, VehicleLimits{}, nullptr).error().where, "local_planner.clock");
  EXPECT_EQ(LocalPlanner::create(LocalPlannerConfig{}, VehicleLimits{2.0, 0.0, 0.15}, &fakeClock).error().where,
            "vehicle.a_max");
  EXPECT_GT(lp.bytes(), 0u);
}

// spec: LOCAL-6 LOCAL-1
TEST(LocalPlanner, staysInsideTheFlightBounds) {
  LocalPlanner lp = makePlanner(trajopt::Backend::NLopt);
  const Eigen::AlignedBox3d bounds(Vec3(0, 0, 0), Vec3(20, 20, 2));
  const VehicleState s{0.0, Vec3(1.0, 1.0, 1.0), Vec3::Zero(), Vec3::Zero()};
  const auto r = lp.plan(scene::frameAt(s.p, {}), s, {s.p, Vec3(-3, -3, 1)}, true, bounds);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.value().certificate.ok);
  for (double t = 0; t <= r.value().trajectory.endTime(); t += 0.01)
    EXPECT_TRUE(bounds.contains(r.value().trajectory.position(t)));
  // Flown frame by frame, as far towards the guide as the window allows: to rest half a cell inside its corner.
  Trajectory flown = r.value().trajectory;
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.1 * k;
    const VehicleState at{t, flown.position(t), flown.velocity(t), flown.acceleration(t)};
    const auto next = lp.plan(scene::frameAt(at.p, {}, 0.0, t), at, {s.p, Vec3(-3, -3, 1)}, true, bounds);
    ASSERT_TRUE(next.ok() && next.value().certificate.ok);
    flown = next.value().trajectory;
  }
  const Vec3 corner = lp.grid().window().min() + Vec3::Constant(0.05);
  EXPECT_NEAR((flown.endPosition() - Vec3(corner.x(), corner.y(), 1.0)).norm(), 0.0, 1e-6);
}

// spec: LOCAL-6
TEST(LocalPlanner, levelFlightInALowWindowReachesTheTarget) {
  // Flight bounds 1.6 m high: the window is 1.5 m high, less than twice window_edge_m.
  LocalPlanner lp = makePlanner(trajopt::Backend::NLopt);
  const Eigen::AlignedBox3d bounds(Vec3(0, 0, 0.2), Vec3(20, 20, 1.8));
  const VehicleState s{0.0, Vec3(10, 10, 1), Vec3::Zero(), Vec3::Zero()};
  const LocalPlan p = lp.plan(scene::frameAt(s.p, {}), s, {s.p, Vec3(11.5, 10, 1)}, true, bounds).value();
  EXPECT_TRUE(p.certificate.ok);
  EXPECT_FALSE(p.stats.failed);
  EXPECT_NEAR((p.trajectory.endPosition() - Vec3(11.5, 10, 1)).norm(), 0.0, 1e-6);
}

// spec: LOCAL-6
TEST(LocalPlanner, aPlanEndingAtRestShortOfTheTargetIsReplannedOnceItEnds) {
  LocalPlanner lp = makePlanner(trajopt::Backend::NLopt);
  const Eigen::AlignedBox3d bounds(Vec3(0, 0, 0), Vec3(20, 20, 2));
  const VehicleState s{0.0, Vec3(10, 1.0, 1), Vec3::Zero(), Vec3::Zero()};
  const std::vector<Vec3> guide{Vec3(10, -1, 1)};  // leaves the flight bounds
  const LocalPlan first = lp.plan(scene::frameAt(s.p, {}), s, guide, true, bounds).value();
  ASSERT_TRUE(first.certificate.ok);
  const double t_end = first.trajectory.endTime();
  const VehicleState mid{0.5 * t_end, first.trajectory.position(0.5 * t_end), first.trajectory.velocity(0.5 * t_end),
                         first.trajectory.acceleration(0.5 * t_end)};
  EXPECT_TRUE(lp.plan(scene::frameAt(mid.p, {}, 0.0, mid.t), mid, guide, true, bounds).value().stats.fast_path);
  const VehicleState after{t_end + 0.1, first.trajectory.endPosition(), Vec3::Zero(), Vec3::Zero()};
  EXPECT_FALSE(lp.plan(scene::frameAt(after.p, {}, 0.0, after.t), after, guide, true, bounds).value().stats.fast_path);
}

// spec: LOCAL-6 LOCAL-7
TEST(LocalPlanner, startInsideTheInflatedObstacleEscapesNeverNearer) {
  // A surface 0.13 m ahead: the start's bound (0.08 m) is below the radius, but the vehicle is in no cell.
  for (auto backend : {trajopt::Backend::NLopt, trajopt::Backend::Ipopt}) {
    LocalPlanner lp = makePlanner(backend);
    std::vector<Vec3> pts;
    scene::addPatch(pts, Vec3(0.13, 0, 0));
    const VehicleState s{1.0, Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    const LocalPlan p = lp.plan(scene::frameAt(Vec3::Zero(), pts, 0.0, 1.0), s, {Vec3(2, 0, 0)}, true).value();
    const double at_start = lp.grid().clearanceBound(s.p);
    ASSERT_GT(at_start, 0.0);
    ASSERT_LT(at_start, lp.limits().radius);
    EXPECT_TRUE(p.stats.failed);
    EXPECT_EQ(p.stats.fallback, Fallback::Escape);
    EXPECT_FALSE(p.certificate.ok);
    EXPECT_GE(p.certificate.min_clearance_m, at_start - 1e-12);
    EXPECT_LE(p.certificate.max_speed, lp.limits().v_max);
    EXPECT_TRUE(lp.grid().free(p.trajectory.endPosition(), lp.config().front_end.margin_m));
    EXPECT_LE(p.trajectory.endPosition().norm(), lp.config().front_end.escape_m + 1e-9);
  }
}
