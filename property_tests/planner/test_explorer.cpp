// The explorer's reaction to a way found blocked in flight (spec/planner.md EXPL-3), to a frame with a return at
// the rig when it visits (EXPL-4), and its optimised motion near the flight bounds (EXPL-6).

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "omnitopo/planner/explorer.h"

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
  Explorer ex = Explorer::create(cfg, VehicleLimits{}, noClock).value();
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

// spec: EXPL-3
TEST(Explorer, aWayBlockedAtTheTargetIsAVisitWhereTheVehicleStops) {
  // The post stands 0.25 m short of the first target, 0.12 m beside its leg (inside the body's 0.15 m corridor):
  // the target sits at a corner its own leg grazes. The vehicle brakes and visits where it comes to rest, short
  // of the target; the leg is not blocked and no attempt is spent. With no margin the same post blocks the leg.
  for (const double margin : {0.5, 0.0}) {
    ExplorerConfig cfg;
    cfg.local_motion = LocalMotion::Follower;
    cfg.correction_range = 0.0;
    cfg.blocked_visit_margin = margin;
    Explorer ex = Explorer::create(cfg, VehicleLimits{}, noClock).value();
    std::optional<Vec3> post;
    Vec3 position = Vec3::Zero(), target_W = Vec3::Zero();
    NodeId target;
    for (int k = 0; k < 400 && ex.stats().visits == 0 && ex.stats().blocked_edges == 0; ++k) {
      const double t = 0.1 * k;
      if (k > 0) position = ex.trajectory().position(t);
      ASSERT_TRUE(ex.step(frameAt(t, position, post)).ok());
      if (!post && ex.target().valid()) {
        target = ex.target();
        target_W = ex.graph().find(target)->position_W;
        const Vec3 along = (target_W - position).normalized();
        post = target_W - 0.25 * along + 0.12 * Vec3(-along.y(), along.x(), 0.0);
      }
    }
    ASSERT_TRUE(target.valid());
    if (margin > 0.0) {
      EXPECT_EQ(ex.stats().blocked_visits, 1u);
      EXPECT_EQ(ex.stats().blocked_edges, 0u);
      ASSERT_EQ(ex.stats().visits, 1u);
      const Node* visited = ex.graph().find(target);
      ASSERT_NE(visited, nullptr);
      EXPECT_EQ(visited->type, NodeType::Waypoint);
      EXPECT_GT((visited->position_W - target_W).head<2>().norm(), cfg.reach_radius);
    } else {
      EXPECT_EQ(ex.stats().blocked_visits, 0u);
      EXPECT_EQ(ex.stats().blocked_edges, 1u);
      EXPECT_EQ(ex.stats().visits, 0u);
    }
  }
}

// spec: EXPL-6
TEST(Explorer, optimisedMotionVisitsAFrontierNearTheFlightBounds) {
  // The frontier furthest north lies 0.02 m inside the flight bounds' north face, nearer to it than the local
  // grid's usable window reaches (0.05 m), and the way to it from the frontier visited before runs along that face
  // and a little outward. Guided to the nearest point the local planner can reach (within reach_radius of the
  // frontier) the vehicle visits it; guided to the frontier itself it would stand at the window's face with no
  // way ahead until its attempts ran out.
  ExplorerConfig cfg;
  cfg.local_motion = LocalMotion::Optimised;
  cfg.correction_range = 0.0;
  NodeId north;
  Vec3 north_W = Vec3::Constant(-1e9);
  {
    Explorer probe = Explorer::create(cfg, VehicleLimits{}, noClock).value();
    ASSERT_TRUE(probe.step(frameAt(0.0, Vec3::Zero(), std::nullopt)).ok());
    for (NodeId f : probe.graph().frontierIds())
      if (const Vec3& p = probe.graph().find(f)->position_W; p.y() > north_W.y()) {
        north = f;
        north_W = p;
      }
  }
  ASSERT_TRUE(north.valid());
  cfg.graph.bounds = Box{Vec3(-6, -6, -1), Vec3(6, north_W.y() + 0.02, 1)};
  Explorer ex = Explorer::create(cfg, VehicleLimits{}, noClock).value();
  ASSERT_TRUE(ex.step(frameAt(0.0, Vec3::Zero(), std::nullopt)).ok());
  ASSERT_EQ(ex.graph().find(north)->position_W, north_W);
  const auto open = [&] { return ex.graph().find(north) && ex.graph().find(north)->type == NodeType::Frontier; };
  for (int k = 1; k < 3000 && open(); ++k) {
    const double t = 0.1 * k;
    ASSERT_TRUE(ex.step(frameAt(t, ex.trajectory().position(t), std::nullopt)).ok());
  }
  ASSERT_NE(ex.graph().find(north), nullptr) << "removed, not visited";
  EXPECT_EQ(ex.graph().find(north)->type, NodeType::Waypoint);
}

namespace {

// Flies to the first target exactly as commanded; while the vehicle is at rest every frame has a return 0.1 m
// beside it (three points, so that min_support keeps it). Returns visit_waits when the first visit was made.
std::size_t waitsBeforeFirstVisit(int visit_wait_frames, bool near_return) {
  ExplorerConfig cfg;
  cfg.local_motion = LocalMotion::Follower;
  cfg.correction_range = 0.0;
  cfg.visit_wait_frames = visit_wait_frames;
  Explorer ex = Explorer::create(cfg, VehicleLimits{}, noClock).value();
  Vec3 position = Vec3::Zero();
  for (int k = 0; k < 400 && ex.stats().visits == 0; ++k) {
    const double t = 0.1 * k;
    if (k > 0) position = ex.trajectory().position(t);
    Frame f = frameAt(t, position, std::nullopt);
    if (near_return && k > 0 && ex.trajectory().velocity(t).norm() < 1e-9)
      for (int q = 0; q < 3; ++q) f.points_B.push_back(Vec3(0.1 + 0.001 * q, 0.0, 0.0).cast<float>());
    EXPECT_TRUE(ex.step(f).ok());
  }
  EXPECT_EQ(ex.stats().visits, 1u);
  return ex.stats().visit_waits;
}

}  // namespace

// spec: EXPL-4
TEST(Explorer, aVisitWaitsForAFrameWithoutAReturnInsideTheSightCorridor) {
  // A return 0.1 m from the rig lies inside the sight corridor (0.25 m): every sight line of a visit from that
  // frame would be blocked. The visit waits visit_wait_frames frames for a clean one, then is made anyway; with
  // clean frames it is made at once.
  EXPECT_EQ(waitsBeforeFirstVisit(3, true), 3u);
  EXPECT_EQ(waitsBeforeFirstVisit(1, true), 1u);
  EXPECT_EQ(waitsBeforeFirstVisit(0, true), 0u);
  EXPECT_EQ(waitsBeforeFirstVisit(3, false), 0u);
}

// spec: EXPL-4
TEST(Explorer, aVisitBesideAReturnStepsAwayFromItOnce) {
  // While the vehicle is at rest every frame holds a return 0.3 m east of it (clean for the corridor, 0.25 m,
  // but nearer than visit_clearance, 0.5 m). At its first target it steps 0.2 m west, once, and visits there,
  // though the return moved with it; with visit_clearance 0 it visits where it first came to rest.
  for (const double clearance : {0.5, 0.0}) {
    ExplorerConfig cfg;
    cfg.local_motion = LocalMotion::Follower;
    cfg.correction_range = 0.0;
    cfg.visit_clearance = clearance;
    Explorer ex = Explorer::create(cfg, VehicleLimits{}, noClock).value();
    Vec3 position = Vec3::Zero();
    std::optional<Vec3> first_rest;
    NodeId target;
    for (int k = 0; k < 400 && ex.stats().visits == 0; ++k) {
      const double t = 0.1 * k;
      if (k > 0) position = ex.trajectory().position(t);
      Frame f = frameAt(t, position, std::nullopt);
      const bool at_rest = k > 0 && ex.trajectory().velocity(t).norm() < 1e-9;
      if (at_rest && target.valid() && !first_rest) first_rest = position;
      if (at_rest)
        for (int q = 0; q < 3; ++q) f.points_B.push_back(Vec3(0.3 + 0.001 * q, 0.0, 0.0).cast<float>());
      ASSERT_TRUE(ex.step(f).ok());
      if (!target.valid()) target = ex.target();
    }
    ASSERT_EQ(ex.stats().visits, 1u);
    ASSERT_TRUE(first_rest.has_value());
    const Vec3 visited = ex.graph().find(target)->position_W;
    if (clearance > 0.0) {
      EXPECT_EQ(ex.stats().visit_steps, 1u);
      EXPECT_NEAR(visited.x(), first_rest->x() - 0.2, 0.01);
      EXPECT_NEAR(visited.y(), first_rest->y(), 0.01);
    } else {
      EXPECT_EQ(ex.stats().visit_steps, 0u);
      EXPECT_NEAR((visited - *first_rest).norm(), 0.0, 1e-9);
    }
  }
}

// spec: EXPL-2
TEST(Explorer, nodeCorrectionVisitsAnInvalidTargetWhereTheVehicleStops) {
  // Once the vehicle moves, a post stands on the line to its target, 0.8 m ahead: node correction finds the target
  // Invalid. By default the vehicle brakes and visits it where it comes to rest, short of it; with
  // correction_visits off the target is removed (the paper's rule). The blocked check is off, so only node
  // correction acts.
  for (const bool visits : {true, false}) {
    ExplorerConfig cfg;
    cfg.local_motion = LocalMotion::Follower;
    cfg.blocked_confirmations = 0;
    cfg.visit_clearance = 0.0;
    cfg.correction_visits = visits;
    Explorer ex = Explorer::create(cfg, VehicleLimits{}, noClock).value();
    std::optional<Vec3> post;
    Vec3 position = Vec3::Zero(), target_W = Vec3::Zero();
    NodeId target;
    for (int k = 0; k < 400 && ex.stats().visits == 0 && ex.stats().removed_by_correction == 0; ++k) {
      const double t = 0.1 * k;
      if (k > 0) position = ex.trajectory().position(t);
      ASSERT_TRUE(ex.step(frameAt(t, position, post)).ok());
      const Vec3 v = ex.trajectory().velocity(t + 0.05);
      if (!post && v.norm() > 0.1) {
        target = ex.target();
        target_W = ex.graph().find(target)->position_W;
        post = position + 0.8 * (target_W - position).normalized();
      }
    }
    ASSERT_TRUE(target.valid());
    if (visits) {
      EXPECT_EQ(ex.stats().correction_visits, 1u);
      EXPECT_EQ(ex.stats().removed_by_correction, 0u);
      ASSERT_NE(ex.graph().find(target), nullptr);
      EXPECT_EQ(ex.graph().find(target)->type, NodeType::Waypoint);
      EXPECT_GT((ex.graph().find(target)->position_W - target_W).norm(), 1.0);
    } else {
      EXPECT_EQ(ex.stats().correction_visits, 0u);
      EXPECT_EQ(ex.stats().removed_by_correction, 1u);
      EXPECT_EQ(ex.graph().find(target), nullptr);
    }
  }
}
