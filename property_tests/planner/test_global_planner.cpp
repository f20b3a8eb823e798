// Global target selection (spec/planner.md PLAN-2): the shortcut, and the ATSP against brute force.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>

#include "omnitopo/planner/global_planner.h"
#include "property_tests/planner/random_graph.h"

using namespace omnitopo;
using namespace omnitopo::planner;

// spec: PLAN-2
RC_GTEST_PROP(GlobalPlanner, shortcutPicksTheNearestAdjacentFrontier, ()) {
  const TopoGraph g = omnitopo::testing::randomGraph(20);
  std::vector<NodeId> waypoints;
  for (NodeId id : g.nodeIds())
    if (g.find(id)->type == NodeType::Waypoint) waypoints.push_back(id);
  const NodeId cur = *rc::gen::elementOf(waypoints);
  const auto plan = planGlobal(g, cur, {}, GlobalPlannerConfig{});
  RC_ASSERT(plan.has_value() == (g.frontierCount() > 0));
  if (!plan) return;
  const Node* n = g.find(cur);
  double best = INFINITY;
  for (const Edge& e : n->adjacent)
    if (g.find(e.to)->type == NodeType::Frontier) best = std::min(best, g.edgeCost(cur, e.to));
  if (std::isfinite(best)) {
    RC_ASSERT(!plan->used_atsp);
    RC_ASSERT(plan->path.cost == best);
  } else {
    RC_ASSERT(plan->used_atsp);
  }
  RC_ASSERT(g.find(plan->target)->type == NodeType::Frontier);
  RC_ASSERT(plan->path.nodes.front() == cur);
  RC_ASSERT(plan->path.nodes.back() == plan->target);
}

// spec: PLAN-2
RC_GTEST_PROP(GlobalPlanner, atspTourIsAnOptimalOpenPathOverAllFrontiers, ()) {
  TopoGraph g = omnitopo::testing::randomGraph(8);
  if (g.frontierCount() == 0) (void)g.addFrontier(Vec3(7, 7, 1), g.start());
  GlobalPlannerConfig cfg;
  cfg.nearest_neighbour_first = false;
  const auto plan = planGlobal(g, g.start(), {}, cfg);
  RC_ASSERT(plan.has_value());
  RC_ASSERT(plan->used_atsp);
  auto frontiers = g.frontierIds();
  RC_ASSERT(plan->tour.size() == frontiers.size());
  auto tourCost = [&](const std::vector<NodeId>& order) {
    double c = 0.0;
    NodeId at = g.start();
    for (NodeId f : order) {
      c += static_cast<double>(std::llround(distancesFrom(g, at)[f.value] * 1000.0));
      at = f;
    }
    return c;
  };
  double best = INFINITY;
  std::sort(frontiers.begin(), frontiers.end());
  do best = std::min(best, tourCost(frontiers));
  while (std::next_permutation(frontiers.begin(), frontiers.end()));
  RC_ASSERT(tourCost(plan->tour) == best);
  RC_ASSERT(plan->target == plan->tour.front());
}

// spec: PLAN-2
TEST(GlobalPlanner, excludedFrontiersAreSkippedAndNoneLeftIsNullopt) {
  GraphConfig cfg;
  TopoGraph g = TopoGraph::create(cfg).value();
  const Descriptor blind = Descriptor::fromRanges(std::vector<float>(180, 0.1f), 5.0f).value();
  ASSERT_TRUE(g.addStart(Vec3(0, 0, 1), blind).ok());
  const NodeId near = g.addFrontier(Vec3(1, 0, 1), g.start()).value();
  const NodeId far = g.addFrontier(Vec3(3, 0, 1), g.start()).value();
  EXPECT_EQ(planGlobal(g, g.start(), {}, GlobalPlannerConfig{})->target, near);
  EXPECT_EQ(planGlobal(g, g.start(), {near}, GlobalPlannerConfig{})->target, far);
  EXPECT_FALSE(planGlobal(g, g.start(), {near, far}, GlobalPlannerConfig{}).has_value());
}
