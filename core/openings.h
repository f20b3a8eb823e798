#pragma once
// Completion on evidence (spec OPEN-1 .. OPEN-4): the free space each waypoint's descriptor saw is a star-shaped
// region around it, bounded by returns (walls, seen) and by open borders (the d_max arc of an empty sector, and
// the shadow behind the nearer side of a depth jump: not seen). A point just beyond an open border that no other
// waypoint saw, free or as the surface of a return, is an unseen opening. Exploration may end only when every
// opening is outside the bounds or has been tried: the rules that make and drop frontiers are heuristics, this
// check is what stands behind "finished".

#include <cstddef>
#include <vector>

#include "omnitopo/core/contract.h"
#include "omnitopo/core/frame.h"
#include "omnitopo/core/node_id.h"
#include "omnitopo/core/result.h"

namespace omnitopo {

class TopoGraph;

/// Parameters of the opening check; validate() before use.
struct OpeningConfig {
  /// Check for openings before declaring exploration finished (the explorer's side); off: the frontier rules
  /// alone decide, as the paper's.
  bool enabled = true;
  /// Probes lie this far beyond an open border (behind a depth jump's nearer side, beyond the d_max arc), metres.
  double margin = 0.4;
  /// A probe counts only when the point this much further out on its bearing is unseen too: unseen space at
  /// least this deep, not a sliver behind a trunk that the views around it have seen. Metres.
  double depth = 1.0;
  /// A probe within this distance behind another waypoint's return counts as seen: it is that surface, metres.
  /// Below margin, so that a view from the same place does not count the shadow behind its own edge as seen.
  double shell = 0.2;
  /// Only a depth jump larger than this casts a shadow worth probing, metres (at least 2 · margin is useful).
  double min_jump = 0.8;
  /// Distance from a frontier placed for an opening to every return of its waypoint, metres: the body radius
  /// plus a margin, smaller than the candidate rules' (a door of 0.8 m leaves 0.4 m either side of its middle).
  double clearance = 0.3;
  /// The frontier is placed toward a point this far beyond the probe (on the line from its waypoint): nearest to
  /// the probe itself, it would hug the corner that casts the shadow, where the vehicle cannot stop. Metres.
  double aim_beyond = 1.0;
  /// OPEN-4: margin in (0, 10], shell in [0, margin), clearance, aim_beyond and depth in [0, 10], min_jump ≥ 2 ·
  /// margin, all finite; otherwise an Error whose where is "graph.openings.<field>".
  Status validate() const;
};

/// One probe just beyond an open border of a waypoint's descriptor.
struct Probe {
  NodeId waypoint;  ///< whose descriptor the border belongs to
  int group = 0;    ///< the open border it probes: an empty run or a depth jump of that descriptor, from 0
  Vec3 position_W;  ///< where, at the waypoint's height
  bool operator==(const Probe&) const = default;  ///< every field equal
};

/// The probes of every open border of every waypoint that no other waypoint has seen and that lie inside the
/// bounds (OPEN-1, OPEN-2), by waypoint id, then group, then distance along the border.
std::vector<Probe> unseenOpenings(const TopoGraph& graph, const OpeningConfig& cfg);

/// True when waypoint `except` aside, some WAYPOINT within d_max of p saw p: inside its free region (nearer than
/// the depth of p's sector, in range) or within `shell` behind that sector's return (OPEN-2).
bool seenByOtherWaypoint(const TopoGraph& graph, const Vec3& p, NodeId except, double shell);

/// What TopoGraph::reopen did.
struct ReopenReport {
  std::size_t openings = 0;           ///< groups of unseen probes found (one per open border)
  std::size_t dropped_placement = 0;  ///< no point with clearance and a clear corridor from the waypoint
  std::size_t dropped_spacing = 0;    ///< crowded by a live node (GRAPH-11's spacing)
  std::size_t dropped_tried = 0;      ///< a removed frontier lies within min_node_spacing: tried and given up
  std::vector<NodeId> added;          ///< the frontiers made for openings, each joined to its waypoint
};

}  // namespace omnitopo
