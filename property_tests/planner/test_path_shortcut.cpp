// Where the follower stops along a node path (spec/planner.md EXPL-7, planner/path_shortcut.h).

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

#include "omnitopo/planner/explorer.h"
#include "omnitopo/planner/path_shortcut.h"
#include "property_tests/core/synthetic_scene.h"

using namespace omnitopo;
using namespace omnitopo::planner;
using omnitopo::testing::Disc;
using omnitopo::testing::Scene;

namespace {

// Distance from the segment a-b (horizontal) to the nearest disc of the scene.
double clearanceOf(const Scene& s, const Vec3& a, const Vec3& b) {
  double best = 1e9;
  for (const Disc& d : s.discs) {
    const Eigen::Vector2d c(d.x, d.y), p = a.head<2>(), q = b.head<2>();
    const Eigen::Vector2d u = q - p;
    const double t = u.squaredNorm() > 0 ? std::clamp((c - p).dot(u) / u.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p + t * u - c).norm() - d.r);
  }
  return best;
}

// A graph whose waypoints were visited along points[1..] (each seeing the scene from there), and the path
// through them from points[0].
struct PathInScene {
  TopoGraph graph;
  std::vector<Vec3> points;
  std::vector<NodeId> nodes;
};

PathInScene visitAlong(const Scene& scene, const std::vector<Vec3>& waypoints, const Vec3& start) {
  GraphConfig cfg;
  PathInScene out{TopoGraph::create(cfg).value(), {start}, {NodeId{}}};
  auto D = [&](const Vec3& p) { return scene.descriptorAt(p.x(), p.y(), cfg.descriptor); };
  NodeId last = out.graph.addStart(waypoints[0], D(waypoints[0])).value().waypoint;
  out.nodes.push_back(last);
  out.points.push_back(waypoints[0]);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const NodeId f = out.graph.addFrontier(waypoints[k], last).value();
    EXPECT_TRUE(out.graph.visit(f, waypoints[k], D(waypoints[k])).ok());
    out.nodes.push_back(f);
    out.points.push_back(waypoints[k]);
    last = f;
  }
  return out;
}

}  // namespace

// spec: EXPL-7
RC_GTEST_PROP(PathShortcut, everyLegFlownPastANodeKeepsTheBodyClearOfTheScene, ()) {
  Scene scene;
  const int discs = *rc::gen::inRange(4, 24);
  for (int k = 0; k < discs; ++k)
    scene.discs.push_back(
        {*rc::gen::inRange(-60, 61) / 10.0, *rc::gen::inRange(-60, 61) / 10.0, *rc::gen::inRange(5, 12) / 10.0});
  auto free = [&](const Vec3& p) { return clearanceOf(scene, p, p) > 0.3; };
  // A walk of waypoints in free space, each leg a short step that itself keeps clear (a graph edge would).
  std::vector<Vec3> walk;
  for (int tries = 0; tries < 20 && walk.empty(); ++tries)
    if (const Vec3 p(*rc::gen::inRange(-60, 61) / 10.0, *rc::gen::inRange(-60, 61) / 10.0, 0.0); free(p))
      walk.push_back(p);
  RC_PRE(!walk.empty());
  const int n = *rc::gen::inRange(2, 16);
  for (int k = 0; k < n; ++k) {
    const double heading = *rc::gen::inRange(0, 360) * M_PI / 180.0, step = *rc::gen::inRange(5, 30) / 10.0;
    const Vec3 next = walk.back() + step * Vec3(std::cos(heading), std::sin(heading), 0.0);
    if (free(next) && clearanceOf(scene, walk.back(), next) > 0.3) walk.push_back(next);
  }
  RC_PRE(walk.size() >= 3u);
  const PathInScene path = visitAlong(scene, walk, walk[0] + Vec3(0.05, 0.0, 0.0));
  const double step = GraphConfig{}.visibility.corridor_half_width - 0.15;
  const std::vector<std::size_t> stops = flownStops(path.graph, path.points, path.nodes, EdgeSet{}, step);
  RC_ASSERT(stops.front() == 0u);
  RC_ASSERT(stops.back() == path.points.size() - 1);
  RC_ASSERT(std::is_sorted(stops.begin(), stops.end()));
  for (std::size_t k = 1; k < stops.size(); ++k) {
    if (stops[k] == stops[k - 1] + 1) continue;  // a leg of the path itself
    RC_TAG("a node flown through");
    RC_ASSERT(clearanceOf(scene, path.points[stops[k - 1]], path.points[stops[k]]) >= 0.15);
  }
}

// spec: EXPL-7
TEST(PathShortcut, aStraightOpenPathIsFlownWithoutStopsAndATurnBehindAWallStops) {
  Scene open;
  std::vector<Vec3> line;
  for (int k = 0; k < 5; ++k) line.push_back(Vec3(k, 0.0, 0.0));
  const PathInScene straight = visitAlong(open, line, Vec3(-0.5, 0.0, 0.0));
  EXPECT_EQ(flownStops(straight.graph, straight.points, straight.nodes, EdgeSet{}, 0.1),
            (std::vector<std::size_t>{0, 5}));
  // A leg found blocked in flight is flown along its nodes next time: the node before its end is a stop. From
  // the first waypoint (the path's start is a node here).
  const std::vector<Vec3> points(straight.points.begin() + 1, straight.points.end());
  const std::vector<NodeId> nodes(straight.nodes.begin() + 1, straight.nodes.end());
  EXPECT_EQ(flownStops(straight.graph, points, nodes, EdgeSet{}, 0.1), (std::vector<std::size_t>{0, 4}));
  EdgeSet blocked;
  blocked.insert(nodes[0], nodes[4]);
  EXPECT_EQ(flownStops(straight.graph, points, nodes, blocked, 0.1), (std::vector<std::size_t>{0, 3, 4}));
  // Round the corner of a block: the first waypoint (where the path starts) is flown through, the corner is a
  // stop (its descriptor sees the line from the start to the last point cross the block).
  Scene corner;
  corner.rects = {{0.5, 0.5, 3.0, 3.0}};
  const PathInScene turn = visitAlong(corner, {Vec3(0, 0, 0), Vec3(3.5, 0, 0), Vec3(3.5, 3.5, 0)}, Vec3(0, 0, 0));
  EXPECT_EQ(flownStops(turn.graph, turn.points, turn.nodes, EdgeSet{}, 0.1), (std::vector<std::size_t>{0, 2, 3}));
  // A frontier is never flown through: it holds no descriptor.
  GraphConfig cfg;
  TopoGraph g = TopoGraph::create(cfg).value();
  const NodeId s = g.addStart(Vec3::Zero(), open.descriptorAt(0, 0, cfg.descriptor)).value().waypoint;
  const NodeId f = g.addFrontier(Vec3(1, 0, 0), s).value();
  EXPECT_EQ(flownStops(g, {Vec3::Zero(), Vec3(1, 0, 0), Vec3(2, 0, 0)}, {s, f, NodeId{}}, EdgeSet{}, 0.1),
            (std::vector<std::size_t>{0, 1, 2}));
}

// spec: EXPL-7
TEST(PathShortcut, flyingThroughNodesNeedsACorridorWiderThanTheBody) {
  ExplorerConfig cfg;
  const VehicleLimits body;
  cfg.graph.visibility.corridor_half_width = 0.1;  // below the body's radius: samples could not be spaced
  EXPECT_EQ(cfg.validate(body).error().where, "explorer.fly_through_nodes");
  cfg.graph.visibility.corridor_half_width = 0.2;  // wider than a 0.15 m body, not than a 0.2 m one
  EXPECT_TRUE(cfg.validate(body).ok());
  EXPECT_EQ(cfg.validate(VehicleLimits{2.0, 2.0, 0.2}).error().where, "explorer.fly_through_nodes");
  cfg.fly_through_nodes = false;
  EXPECT_TRUE(cfg.validate(body).ok());
  EXPECT_TRUE(ExplorerConfig::paperLiteral().validate(body).ok());
  EXPECT_FALSE(ExplorerConfig::paperLiteral().fly_through_nodes);
}
