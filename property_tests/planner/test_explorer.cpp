// The explorer's reaction to a way found blocked in flight (spec/planner.md EXPL-3).

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "planner/explorer.h"

using namespace omnitopo;
using namespace omnitopo::planner;

namespace {

double noClock() { return 0.0; }

// A wall ring of radius 3 m around the origin with an opening between bearings 0.5 and 1.5 rad, plus a post of
// a few points at `post_W` once it is set, all seen from `position` (points in the body frame, level attitude).
Frame frameAt(double stamp, const Vec3& position, const std::optional<Vec3>& post_W) {
  Frame f;
  f.stamp_s = stamp;
  f.T_W_B.translation() = position;
  for (int k = 0; k < 720; ++k) {
    const double a = k * std::numbers::pi / 360;
    if (a > 0.5 && a < 1.5) continue;
    const Vec3 p = Vec3(3 * std::cos(a), 3 * std::sin(a), position.z()) - position;
    f.points_B.push_back(p.cast<float>());
  }
  if (post_W)
    for (int k = 0; k < 8; ++k) {
      const Vec3 p = *post_W + Vec3(0.01 * (k % 3), 0.01 * (k / 3), 0.0) - position;
      f.points_B.push_back(p.cast<float>());
    }
  return f;
}

}  // namespace

// spec: EXPL-3
TEST(Explorer, anEdgeFoundBlockedInFlightIsNotPlannedAgain) {
  // The vehicle follows its commands exactly. Once it moves, a post appears 0.8 m ahead on the edge it flies:
  // the stop is counted, the edge is avoided, and with the start as the only waypoint the blocked frontier
  // cannot be the next target. Node correction is off, so the post cannot remove the target first.
  ExplorerConfig cfg;
  cfg.local_motion = LocalMotion::Follower;  // the blocked check is the follower's (the local planner avoids)
  cfg.correction_range = 0.0;
  Explorer ex = Explorer::create(cfg, noClock).value();
  std::optional<Vec3> post;
  Vec3 position = Vec3::Zero();
  NodeId blocked_target;
  for (int k = 0; k < 400 && !blocked_target.valid(); ++k) {
    const double t = 0.1 * k;
    if (k > 0) position = ex.trajectory().position(t);
    const NodeId before = ex.target();
    auto s = ex.step(frameAt(t, position, post));
    ASSERT_TRUE(s.ok());
    const Vec3 v = ex.trajectory().velocity(t + 0.05);
    if (!post && v.norm() > 0.1) post = position + 0.8 * v.normalized();
    if (ex.stats().blocked_stops > 0) blocked_target = before;
  }
  ASSERT_TRUE(blocked_target.valid());
  EXPECT_EQ(ex.stats().blocked_edges, 1u);
  EXPECT_NE(ex.target(), blocked_target);
  EXPECT_EQ(ex.graph().waypointCount(), 1u);
}
