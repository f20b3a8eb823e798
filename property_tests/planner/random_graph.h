#pragma once
// Random topological graphs for planner properties: a start, frontiers and waypoints joined by random edges.

#include <rapidcheck.h>

#include "omnitopo/core/topo_graph.h"

namespace omnitopo::testing {

/// Builds a connected graph of up to `max_nodes` nodes at random grid positions with extra random edges.
inline TopoGraph randomGraph(int max_nodes) {
  GraphConfig cfg;
  TopoGraph g = TopoGraph::create(cfg).value();
  const Descriptor blind =
      Descriptor::fromRanges(std::vector<float>(static_cast<std::size_t>(cfg.descriptor.sectorCount()), 0.1f), 5.0f)
          .value();
  const auto pos = [] { return Vec3(*rc::gen::inRange(-20, 21) * 0.5, *rc::gen::inRange(-20, 21) * 0.5, 1.0); };
  (void)g.addStart(pos(), blind);
  const int n = *rc::gen::inRange(1, max_nodes);
  for (int k = 0; k < n; ++k) {
    const auto ids = g.nodeIds();
    std::vector<NodeId> waypoints;
    for (NodeId id : ids)
      if (g.find(id)->type == NodeType::Waypoint) waypoints.push_back(id);
    const NodeId parent = *rc::gen::elementOf(waypoints);
    const NodeId f = g.addFrontier(pos(), parent).value();
    if (*rc::gen::inRange(0, 3) == 0) (void)g.visit(f, g.find(f)->position_W, blind);
  }
  const int extra = *rc::gen::inRange(0, n + 1);
  for (int k = 0; k < extra; ++k) {
    const auto ids = g.nodeIds();
    (void)g.connect(*rc::gen::elementOf(ids), *rc::gen::elementOf(ids));  // refused when self or duplicate
  }
  return g;
}

}  // namespace omnitopo::testing
