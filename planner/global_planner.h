#pragma once
// Global target selection (paper IV-E): the nearest frontier directly joined to the current node, else the
// first frontier of an open ATSP tour over all reachable frontiers, with shortest-path costs on the graph.

#include <cstdint>
#include <optional>
#include <vector>

#include "omnitopo/core/topo_graph.h"
#include "omnitopo/planner/graph_search.h"
#include "omnitopo/solvers/atsp/problem.h"

namespace omnitopo::planner {

/// How the next target is chosen.
struct GlobalPlannerConfig {
  bool nearest_neighbour_first = true;    ///< the paper's shortcut: a directly joined frontier wins at once
  std::uint64_t atsp_node_limit = 1'000;  ///< branch-and-bound nodes before the tour is taken as it is
  /// Seed of the ATSP solver's local search (replaces atsp::Options::seed): same graph and seed, same tour.
  std::uint64_t seed = 1;
  /// Error "global.atsp_node_limit" when atsp_node_limit is 0.
  Status validate() const;
};

/// The chosen target and how to get there.
struct GlobalPlan {
  /// The frontier to fly to next.
  NodeId target;
  GraphPath path;            ///< node path from the current node to the target
  std::vector<NodeId> tour;  ///< the ATSP order of frontiers (empty when the shortcut chose)
  /// The target is the tour's first frontier (no joined frontier, or the shortcut off); also true with a single
  /// reachable frontier, which needs no solver run.
  bool used_atsp = false;
  bool proven_optimal = false;  ///< the ATSP tour is optimal (when used)
};

/// The next target from `current` (a live node), skipping frontiers in `excluded` and never using an edge in
/// `avoid`; nullopt when no reachable frontier is left (PLAN-2). `atsp_options.now_s` (optional) bounds the ATSP by
/// its time_limit_s; its node_limit and seed are replaced by cfg's.
std::optional<GlobalPlan> planGlobal(const TopoGraph& g, NodeId current, const std::vector<NodeId>& excluded,
                                     const GlobalPlannerConfig& cfg, const atsp::Options& atsp_options = {},
                                     const EdgeSet& avoid = {});

}  // namespace omnitopo::planner
