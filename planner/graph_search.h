#pragma once
// Shortest paths on the topological graph (edge costs are Euclidean, so straight-line distance is an
// admissible A* heuristic).

#include <optional>
#include <vector>

#include "core/topo_graph.h"

namespace omnitopo::planner {

/// A node path and its length in metres.
struct GraphPath {
  std::vector<NodeId> nodes;  ///< from the source to the goal, both included
  double cost = 0.0;
};

/// A* from `from` to `to`; nullopt when either is not a live node or no path exists.
std::optional<GraphPath> shortestPath(const TopoGraph& g, NodeId from, NodeId to);

/// Shortest path lengths from `from` to every id (indexed by NodeId::value; +inf where unreachable or removed).
/// One Dijkstra run: the rows of the ATSP cost matrix need a source's distances to every frontier at once.
std::vector<double> distancesFrom(const TopoGraph& g, NodeId from);

}  // namespace omnitopo::planner
