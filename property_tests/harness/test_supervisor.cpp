// The watchdogs and the mode machine (spec/harness.md HARN-3): every fault ends in a hover setpoint at the
// vehicle's measured position within one setpoint period, said once, and never moves afterwards.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/harness/supervisor.h"

using namespace omnitopo;
using namespace omnitopo::harness;

namespace {

constexpr double kPeriod = 0.02;  // 50 Hz setpoints

// Exploring along a straight trajectory at 1 m/s from x = 0, odometry and clouds every tick up to t_fault.
struct Flight {
  Supervisor sup{WatchdogConfig{}};
  planner::Trajectory traj = planner::Trajectory::restToRest({Vec3(0, 0, 1), Vec3(20, 0, 1)}, 0.0, 1.0, 2.0).value();
  int k = 0;  // ticks so far: t is k periods, not a sum of periods (its rounding would move the timeouts)
  double t = 0.0;
  Flight() {
    sup.odometry(0.0, Vec3(0, 0, 1));
    EXPECT_TRUE(sup.start(0.0).ok());
    sup.cloud(0.0);
    sup.command(traj, true, false);
  }
  // Ticks with fresh inputs (the vehicle 0.05 m behind its setpoint) until time `until`.
  void flyUntil(double until) {
    for (; t + kPeriod <= until + 1e-12; t = ++k * kPeriod) {
      sup.odometry(t, traj.position(t) - Vec3(0.05, 0, 0));
      sup.cloud(t);
      auto sp = sup.tick(t);
      ASSERT_TRUE(sp.has_value());
      ASSERT_FALSE(sp->hover);
    }
  }
  Vec3 measured() const { return traj.position(t - kPeriod) - Vec3(0.05, 0, 0); }
};

// The fault's hold: the next tick is a hover at `at`, later ticks hold the same point, one alarm.
void expectHold(Flight& f, double from, const Vec3& at, Fault fault) {
  auto sp = f.sup.tick(from + kPeriod);
  ASSERT_TRUE(sp.has_value());
  EXPECT_TRUE(sp->hover);
  EXPECT_EQ(sp->v_W, Vec3::Zero());
  EXPECT_EQ(sp->a_W, Vec3::Zero());
  EXPECT_LT((sp->p_W - at).norm(), 1e-12);
  EXPECT_EQ(f.sup.mode(), Mode::Holding);
  ASSERT_TRUE(f.sup.lastFault().has_value());
  EXPECT_EQ(*f.sup.lastFault(), fault);
  auto alarm = f.sup.takeAlarm();
  ASSERT_TRUE(alarm.has_value());
  EXPECT_NE(alarm->find(faultName(fault)), std::string::npos) << *alarm;
  EXPECT_FALSE(f.sup.takeAlarm().has_value()) << "said twice";
  // Later inputs never move the hold.
  f.sup.odometry(from + 1.0, Vec3(7, 7, 7));
  auto later = f.sup.tick(from + 1.0);
  ASSERT_TRUE(later.has_value());
  EXPECT_TRUE(later->hover);
  EXPECT_LT((later->p_W - at).norm(), 1e-12);
  EXPECT_FALSE(f.sup.start(from + 1.0).ok()) << "a fault is not resumed";
}

}  // namespace

// spec: HARN-3
TEST(Watchdog, staleOdometryHoldsAtTheLastMeasuredPositionWithinOnePeriod) {
  Flight f;
  f.flyUntil(2.0);
  const Vec3 last = f.measured();
  const double last_odom = f.t - kPeriod;
  const double timeout = WatchdogConfig{}.odometry_timeout_s;
  // No more odometry: clouds keep coming. Ticks up to the timeout fly on; the first tick past it holds.
  double t = f.t;
  for (int k = f.k;; ++k) {
    t = k * kPeriod;
    f.sup.cloud(t);
    auto sp = f.sup.tick(t);
    ASSERT_TRUE(sp.has_value());
    if (sp->hover) break;
    ASSERT_LE(t - last_odom, timeout + 1e-9) << "flew on past the timeout";
  }
  EXPECT_GE(t - last_odom, timeout - 1e-9) << "held before the timeout";
  EXPECT_LE(t - last_odom, timeout + kPeriod + 1e-9) << "held later than one period after the timeout";
  expectHold(f, t, last, Fault::StaleOdometry);
}

// spec: HARN-3
TEST(Watchdog, staleCloudsHold) {
  Flight f;
  f.flyUntil(1.0);
  const double last_cloud = f.t - kPeriod;
  const double timeout = WatchdogConfig{}.cloud_timeout_s;
  // Odometry keeps coming, clouds do not: the hold is where the vehicle was measured at the tick that held.
  double t = f.t;
  Vec3 last;
  for (int k = f.k;; ++k) {
    t = k * kPeriod;
    last = f.traj.position(t);
    f.sup.odometry(t, last);
    auto sp = f.sup.tick(t);
    ASSERT_TRUE(sp.has_value());
    if (sp->hover) break;
    ASSERT_LE(t - last_cloud, timeout + 1e-9) << "flew on past the timeout";
  }
  EXPECT_GE(t - last_cloud, timeout - 1e-9) << "held before the timeout";
  EXPECT_LE(t - last_cloud, timeout + kPeriod + 1e-9) << "held later than one period after the timeout";
  expectHold(f, t, last, Fault::StaleCloud);
}

// spec: HARN-3
TEST(Watchdog, eventFaultsHoldFromTheNextTick) {
  for (Fault fault : {Fault::BadOdometry, Fault::UnexpectedFrame, Fault::PlannerFailed, Fault::TimeJumpedBack}) {
    Flight f;
    f.flyUntil(1.5);
    const Vec3 last = f.measured();
    f.sup.fault(fault, "the figure", f.t - kPeriod / 2);
    expectHold(f, f.t - kPeriod / 2, last, fault);
  }
}

// spec: HARN-3
TEST(Watchdog, nodeClockGoingBackHolds) {
  Flight f;
  f.flyUntil(1.0);
  const Vec3 last = f.measured();
  auto sp = f.sup.tick(f.t - 0.5);
  ASSERT_TRUE(sp.has_value());
  EXPECT_TRUE(sp->hover);
  EXPECT_LT((sp->p_W - last).norm(), 1e-12);
  EXPECT_EQ(*f.sup.lastFault(), Fault::TimeJumpedBack);
}

// spec: HARN-3
TEST(Supervisor, pauseHoldsOnTheTrajectoryAndResumesWithoutAJump) {
  Flight f;
  f.flyUntil(1.0);
  const double t_pause = f.t;
  const Vec3 at = f.traj.position(t_pause);
  ASSERT_TRUE(f.sup.pause(t_pause).ok());
  for (double t = t_pause; t < t_pause + 5.0; t += kPeriod) {
    f.sup.odometry(t, at);
    auto sp = f.sup.tick(t);
    ASSERT_TRUE(sp->hover);
    ASSERT_LT((sp->p_W - at).norm(), 1e-12);
  }
  const double t_resume = t_pause + 5.0;
  ASSERT_TRUE(f.sup.start(t_resume).ok());
  EXPECT_NEAR(f.sup.plannerTime(t_resume), t_pause, 1e-9);
  f.sup.odometry(t_resume, at);
  f.sup.cloud(t_resume);
  auto sp = f.sup.tick(t_resume);
  ASSERT_FALSE(sp->hover);
  EXPECT_LT((sp->p_W - at).norm(), 1e-9);
}

// spec: HARN-3
RC_GTEST_PROP(Supervisor, aHoldNeverMovesWhateverComesAfter, ()) {
  Flight f;
  f.flyUntil(0.2 * *rc::gen::inRange(1, 40));
  const Vec3 at = f.measured();
  f.sup.fault(*rc::gen::element(Fault::BadOdometry, Fault::PlannerFailed, Fault::UnexpectedFrame), "x", f.t);
  double t = f.t;
  const int n = *rc::gen::inRange(1, 50);
  for (int i = 0; i < n; ++i) {
    t += 0.001 * *rc::gen::inRange(1, 200);
    switch (*rc::gen::inRange(0, 5)) {
      case 0: f.sup.odometry(t, Vec3(i, -i, 1)); break;
      case 1: f.sup.cloud(t); break;
      case 2: f.sup.command(f.traj, true, *rc::gen::arbitrary<bool>()); break;
      case 3: (void)f.sup.start(t); break;
      default: (void)f.sup.pause(t); break;
    }
    auto sp = f.sup.tick(t);
    RC_ASSERT(sp.has_value());
    RC_ASSERT(sp->hover);
    RC_ASSERT((sp->p_W - at).norm() < 1e-12);
  }
}
