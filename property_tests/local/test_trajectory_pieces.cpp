// Trajectories made of polynomial pieces, as the local planner flies them (spec/local.md LOCAL-8).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "omnitopo/planner/trajectory.h"
#include "omnitopo/solvers/trajectory/bspline.h"

using namespace omnitopo;
using namespace omnitopo::planner;

namespace {

// A random uniform cubic B-spline from a given start state, as pieces starting at t0.
std::vector<PolyPiece> genPieces(double t0, const Vec3& p, const Vec3& v, const Vec3& a) {
  trajopt::UniformBSpline s;
  s.t0 = t0;
  s.dt = *rc::gen::inRange(5, 40) / 100.0;
  const auto start = trajopt::startControlPoints(p, v, a, s.dt);
  s.control.assign(start.begin(), start.end());
  const int more = *rc::gen::inRange(1, 8);
  for (int k = 0; k < more; ++k)
    s.control.push_back(s.control.back() +
                        Vec3(*rc::gen::inRange(-30, 30), *rc::gen::inRange(-30, 30), *rc::gen::inRange(-10, 10)) /
                            100.0);
  std::vector<PolyPiece> pieces;
  for (std::size_t i = 0; i < s.spans(); ++i)
    pieces.push_back(PolyPiece{t0 + static_cast<double>(i) * s.dt, s.dt, s.span(i)});
  return pieces;
}

Vec3 genVec(int range) {
  return Vec3(*rc::gen::inRange(-range, range), *rc::gen::inRange(-range, range), *rc::gen::inRange(-range, range)) /
         100.0;
}

}  // namespace

// spec: LOCAL-8 LOCAL-5
RC_GTEST_PROP(TrajectoryPieces, startAtTheGivenStateAndAreContinuous, ()) {
  const Vec3 p = genVec(300), v = genVec(150), a = genVec(150);
  const double t0 = *rc::gen::inRange(0, 100) / 10.0;
  const Trajectory t = Trajectory::fromPieces(genPieces(t0, p, v, a)).value();
  RC_ASSERT((t.position(t0) - p).norm() < 1e-9);
  RC_ASSERT((t.velocity(t0) - v).norm() < 1e-9);
  RC_ASSERT((t.acceleration(t0) - a).norm() < 1e-9);
  RC_ASSERT(t.startTime() == t0);
  for (std::size_t k = 1; k < t.pieces().size(); ++k) {
    const PolyPiece &prev = t.pieces()[k - 1], &next = t.pieces()[k];
    RC_ASSERT((prev.end() - next.position(0)).norm() < 1e-9);
    RC_ASSERT((prev.velocity(prev.duration) - next.velocity(0)).norm() < 1e-9);
    RC_ASSERT((prev.acceleration(prev.duration) - next.acceleration(0)).norm() < 1e-9);
  }
  RC_ASSERT((t.position(t.endTime() + 5) - t.pieces().back().end()).norm() == 0.0);
  RC_ASSERT(t.velocity(t.endTime() + 5) == Vec3::Zero());
  // The length is the integral of the speed: compare with a fine polyline.
  double polyline = 0;
  for (int i = 0; i < 4000; ++i) {
    const double s0 = t0 + (t.endTime() - t0) * i / 4000.0, s1 = t0 + (t.endTime() - t0) * (i + 1) / 4000.0;
    polyline += (t.position(s1) - t.position(s0)).norm();
  }
  RC_ASSERT(std::abs(t.length() - polyline) < 1e-4 * (1 + polyline));
}

// spec: LOCAL-8
RC_GTEST_PROP(TrajectoryPieces, brakingFromAPieceIsContinuousAndStops, ()) {
  const Trajectory t = Trajectory::fromPieces(genPieces(0.0, Vec3::Zero(), genVec(150), Vec3::Zero())).value();
  const double cut = *rc::gen::inRange(0, 1000) / 1000.0 * t.endTime();
  const Trajectory b = t.brakeAt(cut, 2.0);
  RC_ASSERT((b.position(cut) - t.position(cut)).norm() < 1e-9);
  RC_ASSERT((b.velocity(cut) - t.velocity(cut)).norm() < 1e-9);
  const double v = t.velocity(cut).norm();
  RC_ASSERT(std::abs(b.endTime() - (std::max(cut, 0.0) + v / 2.0)) < 1e-9);
  RC_ASSERT(b.velocity(b.endTime() + 1e-6).norm() == 0.0);
  const Trajectory next =
      Trajectory::restToRest({b.endPosition(), b.endPosition() + Vec3(1, 0, 0)}, b.endTime(), 1, 1).value();
  const Trajectory joined = b.then(next);
  RC_ASSERT((joined.endPosition() - next.endPosition()).norm() < 1e-12);
  RC_ASSERT((joined.position(cut) - t.position(cut)).norm() < 1e-9);
}

// spec: LOCAL-8
TEST(TrajectoryPieces, badPiecesAreErrors) {
  EXPECT_EQ(Trajectory::fromPieces({}).error().where, "trajectory.pieces");
  PolyPiece a{0.0, 1.0, Eigen::Matrix<double, 3, 4>::Zero()};
  PolyPiece b = a;
  b.t_start = 1.5;
  EXPECT_EQ(Trajectory::fromPieces({a, b}).error().where, "trajectory.pieces[1]");
  b.t_start = 1.0;
  b.coeffs(0, 0) = 1.0;
  EXPECT_EQ(Trajectory::fromPieces({a, b}).error().where, "trajectory.pieces[1]");
  a.duration = 0.0;
  EXPECT_EQ(Trajectory::fromPieces({a}).error().where, "trajectory.pieces[0]");
  const Trajectory s = Trajectory::stop(Vec3(1, 0, 0), Vec3(2, 0, 0), 3.0, 2.0);
  EXPECT_NEAR(s.endTime(), 4.0, 1e-12);
  EXPECT_NEAR((s.endPosition() - Vec3(2, 0, 0)).norm(), 0.0, 1e-12);
}
