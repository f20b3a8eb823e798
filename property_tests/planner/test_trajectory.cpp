// Rest-to-rest trajectories and braking (spec/planner.md PLAN-3, EXPL-4).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "omnitopo/planner/trajectory.h"

using namespace omnitopo;
using namespace omnitopo::planner;

namespace {
rc::Gen<std::vector<Vec3>> genPolyline() {
  return rc::gen::container<std::vector<Vec3>>(
      static_cast<std::size_t>(*rc::gen::inRange(1, 7)),
      rc::gen::apply([](int x, int y) { return Vec3(x * 0.1, y * 0.1, 1.0); }, rc::gen::inRange(-100, 100),
                     rc::gen::inRange(-100, 100)));
}
}  // namespace

// spec: PLAN-3
RC_GTEST_PROP(Trajectory, restToRestRespectsLimitsPassesEveryPointAndIsTimeOptimal, ()) {
  const auto pts = *genPolyline();
  const double v_max = *rc::gen::element(0.5, 1.0, 2.0), a_max = *rc::gen::element(0.5, 2.0, 4.0);
  const double t0 = *rc::gen::inRange(0, 100) * 0.1;
  const auto traj = Trajectory::restToRest(pts, t0, v_max, a_max);
  RC_ASSERT(traj.ok());
  const Trajectory& t = traj.value();
  double expected_end = t0;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double L = (pts[k] - pts[k - 1]).norm();
    if (L == 0) continue;
    const double v = std::min(v_max, std::sqrt(L * a_max));
    expected_end += 2 * v / a_max + (L - v * v / a_max) / v;
  }
  RC_ASSERT(std::abs(t.endTime() - expected_end) < 1e-9);
  RC_ASSERT((t.endPosition() - pts.back()).norm() < 1e-9);
  RC_ASSERT((t.position(t0 - 1) - pts.front()).norm() == 0.0);
  for (double s = t0; s <= t.endTime(); s += 0.005) {
    RC_ASSERT(t.velocity(s).norm() <= v_max * (1 + 1e-9));
    RC_ASSERT(t.acceleration(s).norm() <= a_max * (1 + 1e-9));
  }
  // At rest at every point it passes (the braking arcs end there).
  std::size_t rests = 0;
  for (const Arc& a : t.arcs())
    if (a.a < 0 && std::abs(a.speed(a.duration)) < 1e-9) {
      ++rests;
      bool near_point = false;
      for (const Vec3& p : pts) near_point |= (a.end() - p).norm() < 1e-9;
      RC_ASSERT(near_point);
    }
  std::size_t moves = 0;
  for (std::size_t k = 1; k < pts.size(); ++k) moves += (pts[k] - pts[k - 1]).norm() > 0 ? 1 : 0;
  RC_ASSERT(rests == moves);
}

// spec: PLAN-3 EXPL-4
RC_GTEST_PROP(Trajectory, brakingIsContinuousAndStopsWithinItsDistance, ()) {
  auto pts = *genPolyline();
  pts.push_back(pts.back() + Vec3(3, 0, 0));
  const double a_max = 2.0;
  const Trajectory t = Trajectory::restToRest(pts, 0.0, 2.0, a_max).value();
  const double cut = *rc::gen::inRange(0, 1000) / 1000.0 * t.endTime();
  const Trajectory b = t.brakeAt(cut, a_max);
  RC_ASSERT((b.position(cut) - t.position(cut)).norm() < 1e-9);
  RC_ASSERT((b.velocity(cut) - t.velocity(cut)).norm() < 1e-9);
  const double v = t.velocity(cut).norm();
  RC_ASSERT(std::abs(b.endTime() - (cut + v / a_max)) < 1e-9);
  RC_ASSERT(std::abs((b.endPosition() - t.position(cut)).norm() - v * v / (2 * a_max)) < 1e-9);
  for (double s = cut; s <= b.endTime(); s += 0.005) RC_ASSERT(b.acceleration(s).norm() <= a_max * (1 + 1e-9));
  const Trajectory next =
      Trajectory::restToRest({b.endPosition(), b.endPosition() + Vec3(1, 1, 0)}, b.endTime(), 2.0, a_max).value();
  const Trajectory joined = b.then(next);
  RC_ASSERT(std::abs(joined.endTime() - next.endTime()) < 1e-12);
}

// spec: PLAN-3
TEST(Trajectory, badInputIsAnError) {
  EXPECT_EQ(Trajectory::restToRest({}, 0, 1, 1).error().where, "trajectory");
  EXPECT_EQ(Trajectory::restToRest({Vec3::Zero()}, 0, 0, 1).error().where, "trajectory.v_max");
  EXPECT_EQ(Trajectory::restToRest({Vec3::Zero()}, 0, 1, -1).error().where, "trajectory.a_max");
  EXPECT_EQ(Trajectory::restToRest({Vec3::Zero(), Vec3(NAN, 0, 0)}, 0, 1, 1).error().where, "trajectory.points[1]");
  const Trajectory h = Trajectory::hold(Vec3(1, 2, 3), 5.0);
  EXPECT_EQ(h.position(100), Vec3(1, 2, 3));
  EXPECT_EQ(h.velocity(6), Vec3::Zero());
}
