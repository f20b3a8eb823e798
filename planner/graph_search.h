#pragma once
// Shortest paths on the topological graph (edge costs are Euclidean, so straight-line distance is an
// admissible A* heuristic).

#include <cstdint>
#include <optional>
#include <vector>

#include "omnitopo/core/topo_graph.h"

namespace omnitopo::planner {

/// A node path and its length in metres.
struct GraphPath {
  std::vector<NodeId> nodes;  ///< from the source to the goal, both included
  double cost = 0.0;          ///< sum of the edge costs along it (TopoGraph::edgeCost), metres
};

/// Undirected edges a search must not use (the explorer's edges found blocked in flight). Sorted keys: the
/// same insertions give the same set, whatever their order.
class EdgeSet {
 public:
  /// Adds the edge {a, b} (either order); no effect when it is there already.
  void insert(NodeId a, NodeId b);
  /// True when the edge {a, b} (either order) was inserted.
  bool contains(NodeId a, NodeId b) const;
  /// Number of distinct edges held.
  std::size_t size() const { return keys_.size(); }
  /// Bytes held by the keys (capacity).
  std::size_t bytes() const { return keys_.capacity() * sizeof(std::uint64_t); }
  /// Its keys with their capacity, for a checkpoint (CKPT-3).
  void saveState(StateWriter& out) const;
  /// Replaces the keys with saveState's; a fault (cut short, keys not ascending) is left in the reader.
  void loadState(StateReader& in);

 private:
  static std::uint64_t key(NodeId a, NodeId b);
  std::vector<std::uint64_t> keys_;
};

/// A* from `from` to `to` over edges not in `avoid`; nullopt when either is not a live node or no path exists.
std::optional<GraphPath> shortestPath(const TopoGraph& g, NodeId from, NodeId to, const EdgeSet& avoid = {});

/// Shortest path lengths from `from` to every id over edges not in `avoid` (indexed by NodeId::value; +inf where
/// unreachable or removed). One Dijkstra run: the rows of the ATSP cost matrix need a source's distances to every
/// frontier at once.
std::vector<double> distancesFrom(const TopoGraph& g, NodeId from, const EdgeSet& avoid = {});

}  // namespace omnitopo::planner
