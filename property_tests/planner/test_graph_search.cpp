// A* and Dijkstra on the topological graph (spec/planner.md PLAN-1).

#include <cmath>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/planner/graph_search.h"
#include "property_tests/planner/random_graph.h"

using namespace omnitopo;
using namespace omnitopo::planner;

// spec: PLAN-1
RC_GTEST_PROP(GraphSearch, aStarCostEqualsDijkstraAndFollowsEdges, ()) {
  const TopoGraph g = omnitopo::testing::randomGraph(25);
  const auto ids = g.nodeIds();
  const NodeId a = *rc::gen::elementOf(ids), b = *rc::gen::elementOf(ids);
  const auto d = distancesFrom(g, a);
  const auto path = shortestPath(g, a, b);
  RC_ASSERT(path.has_value());  // GRAPH-5: everything is reachable
  RC_ASSERT(path->nodes.front() == a);
  RC_ASSERT(path->nodes.back() == b);
  // The same search avoiding some of the path's edges never uses them and still agrees with Dijkstra.
  EdgeSet avoid;
  for (std::size_t k = 1; k < path->nodes.size(); ++k)
    if (*rc::gen::arbitrary<bool>()) avoid.insert(path->nodes[k], path->nodes[k - 1]);
  const auto d_avoid = distancesFrom(g, a, avoid);
  const auto detour = shortestPath(g, a, b, avoid);
  RC_ASSERT(detour.has_value() == std::isfinite(d_avoid[b.value]));
  if (detour) {
    RC_ASSERT(std::abs(detour->cost - d_avoid[b.value]) < 1e-9);
    RC_ASSERT(detour->cost >= path->cost - 1e-9);
    for (std::size_t k = 1; k < detour->nodes.size(); ++k)
      RC_ASSERT(!avoid.contains(detour->nodes[k - 1], detour->nodes[k]));
  }
  double sum = 0.0;
  for (std::size_t k = 1; k < path->nodes.size(); ++k) {
    const Node* n = g.find(path->nodes[k - 1]);
    const auto e =
        std::find_if(n->adjacent.begin(), n->adjacent.end(), [&](const Edge& x) { return x.to == path->nodes[k]; });
    RC_ASSERT(e != n->adjacent.end());
    sum += g.edgeCost(path->nodes[k - 1], path->nodes[k]);
  }
  RC_ASSERT(std::abs(sum - path->cost) < 1e-9);
  RC_ASSERT(std::abs(path->cost - d[b.value]) < 1e-9);
}

// spec: PLAN-1
TEST(GraphSearch, unknownNodesHaveNoPath) {
  GraphConfig cfg;
  TopoGraph g = TopoGraph::create(cfg).value();
  EXPECT_FALSE(shortestPath(g, NodeId{0}, NodeId{1}).has_value());
  const auto d = distancesFrom(g, NodeId{3});
  EXPECT_TRUE(d.empty());
}
