#pragma once
// The sparse topological graph (paper III-A, IV-C): visited WAYPOINT nodes holding their descriptor and
// unvisited FRONTIER nodes, joined by line-of-sight edges with Euclidean costs. Spec: GRAPH-1 .. GRAPH-13, OPEN-3.
// Every operation either succeeds or returns an Error and leaves the graph exactly as it was (GRAPH-10).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "omnitopo/core/descriptor.h"
#include "omnitopo/core/frontier.h"
#include "omnitopo/core/node_id.h"
#include "omnitopo/core/openings.h"
#include "omnitopo/core/packed_descriptor.h"
#include "omnitopo/core/spatial_hash.h"
#include "omnitopo/core/state_bytes.h"
#include "omnitopo/core/visibility.h"

namespace omnitopo {

/// Visited (WAYPOINT) or not yet visited (FRONTIER).
enum class NodeType { Waypoint, Frontier };

/// One half of an undirected edge, stored at each end. Its cost is not stored: TopoGraph::edgeCost computes it
/// from the ends' positions (GRAPH-2), so a visit that moves a node can leave no cost stale.
struct Edge {
  /// The node at the other end.
  NodeId to;
  auto operator<=>(const Edge&) const = default;  ///< by `to`: adjacency lists are sorted by it
};

/// A graph node. A waypoint holds its visit's descriptor packed; frontiers hold none.
struct Node {
  /// Its id, the index of its slot in the graph (never reused, GRAPH-6).
  NodeId id;
  /// FRONTIER until it is visited, then WAYPOINT for good.
  NodeType type = NodeType::Frontier;
  /// World position, metres, finite (GRAPH-9): a frontier where it was placed (its candidate, or addFrontier's
  /// position); a waypoint where the vehicle was when it visited it (the visit moves the node there).
  Vec3 position_W = Vec3::Zero();
  PackedDescriptor descriptor;  ///< n sectors for a waypoint, empty for a frontier (GRAPH-4, DESC-8)
  std::vector<Edge> adjacent;   ///< N_adj, ascending by id; N^f_adj is TopoGraph::frontierNeighbours
  NodeId parent;                ///< the waypoint that created this node; invalid for the start
  /// Every field equal.
  bool operator==(const Node&) const = default;
};

/// An axis-aligned box in the world frame, metres.
struct Box {
  /// The lower corner; GraphConfig::validate wants it finite and below max on every axis.
  Vec3 min = Vec3::Zero();
  /// The upper corner.
  Vec3 max = Vec3::Zero();
  /// True when min ≤ p ≤ max on every axis (the faces belong to the box).
  bool contains(const Vec3& p) const { return (p.array() >= min.array()).all() && (p.array() <= max.array()).all(); }
  /// Same corners.
  bool operator==(const Box&) const = default;
};

/// Everything the graph needs to grow; validate() before use.
struct GraphConfig {
  /// How every descriptor given to the graph was made: its n and d_max must match (GRAPH-4), h is the height
  /// band of sight lines, d_max the reach of line-of-sight edges and the spatial index's cell size.
  DescriptorConfig descriptor;
  /// How a visit's candidates are made (FRONT-1 .. FRONT-8).
  FrontierConfig frontier;
  /// How sight lines are judged: redundancy filter, line-of-sight edges, node correction (VIS-3, VIS-4).
  VisibilityConfig visibility;
  double min_node_spacing = 1.0;  ///< a candidate this near any node not seen behind an obstacle is dropped, metres
  /// A candidate nearer than this to a FRONTIER is dropped too (metres; below min_node_spacing it changes
  /// nothing): that frontier's own visit will look there. A waypoint's look is already taken, and the redundancy
  /// filter judges what it saw. Tunnel seeds 1-3: 0.74x the exploration time of 1 m.
  double min_frontier_spacing = 2.0;
  /// The redundancy filter asks waypoints within this distance (metres, ≤ d_max; 0 means d_max, the paper's).
  /// Nearer waypoints see more reliably, and a room glimpsed through a door from afar keeps its frontier.
  double redundancy_range = 0.0;
  std::optional<Box> bounds;  ///< exploration box: candidates outside it are dropped
  /// What reopen() looks for before exploration may end (OPEN-1 .. OPEN-4).
  OpeningConfig openings;

  /// The paper read literally: minimum depth per sector, window visibility (Δθ = 10°), heading filter,
  /// midpoints, no merging or spacing.
  static GraphConfig paperLiteral();
  /// The descriptor, frontier and visibility configs, then min_node_spacing, min_frontier_spacing and
  /// redundancy_range in [0, d_max] ("graph.<field>"), bounds finite with min < max ("graph.bounds"); the first
  /// bad field is named.
  Status validate() const;
};

/// What one visit did.
struct VisitReport {
  /// The node that became (or was added as) the waypoint.
  NodeId waypoint;
  CandidateSet candidates;           ///< as generated from the descriptor, with their drop counts
  std::size_t dropped_bounds = 0;    ///< outside the exploration box
  std::size_t dropped_spacing = 0;   ///< crowded by a node within its spacingOf() (crowdedFrom)
  std::size_t dropped_observed = 0;  ///< already observed by another waypoint (observedByWaypoints)
  std::vector<NodeId> added;         ///< the new frontier nodes
  std::vector<NodeId> connected;     ///< nodes joined to the waypoint by the connectivity update
  /// Frontiers of other waypoints that the visited frontier's spacing had kept out (GRAPH-13), each joined to the
  /// waypoint whose descriptor gave it.
  std::vector<NodeId> revived;
};

/// The verdict of node correction on a target.
enum class TargetCheck {
  Valid,    ///< no obstacle of the current descriptor on the line to it (Clear, BlockedByUnknown or OutOfRange)
  Invalid,  ///< an obstacle of the current descriptor stands on the line to it: remove it
};

/// The topological graph. Ids are stable and never reused.
class TopoGraph {
 public:
  /// An empty graph; Error if the config is invalid.
  static Result<TopoGraph> create(const GraphConfig& cfg);

  /// Adds the start waypoint at position_W with descriptor D and grows frontiers from it. Only once.
  /// Error (the graph unchanged, GRAPH-10): a start exists already, position_W is not finite, or D's size, d_max
  /// or entries do not fit the graph's descriptor config.
  Result<VisitReport> addStart(const Vec3& position_W, const Descriptor& D);
  /// Visits frontier id from position_W (where D was taken; the node moves there): FRONTIER → WAYPOINT,
  /// new frontiers from D not observed by any other waypoint, and line-of-sight edges from D (GRAPH-11 to 13).
  /// Error (the graph unchanged): id is not a live FRONTIER, position_W is not finite, or D does not fit the graph.
  Result<VisitReport> visit(NodeId id, const Vec3& position_W, const Descriptor& D);
  /// OPEN-3: for each open border with unseen probes (unseenOpenings), a frontier placed toward the middle of
  /// the unseen part with openings.clearance and a clear corridor from its waypoint, joined to it; an opening
  /// whose point is out of bounds, crowded (GRAPH-11's spacing) or within min_node_spacing of a removed frontier
  /// or of a place an earlier reopen offered (tried already) is counted, not added: each place is offered once,
  /// so that exploration ends. Error (the graph unchanged) before the start exists.
  Result<ReopenReport> reopen();
  /// Adds a frontier at position_W joined to the waypoint parent (no checks of sight; a low-level operation).
  /// Error (the graph unchanged): parent is not a live WAYPOINT, or position_W is not finite.
  Result<NodeId> addFrontier(const Vec3& position_W, NodeId parent);
  /// Joins two distinct existing nodes that are not yet joined. Error (the graph unchanged): either is not live,
  /// a == b, or they are joined already.
  Status connect(NodeId a, NodeId b);
  /// Removes a frontier node and every edge to it (node correction, unreachable targets). Error (the graph
  /// unchanged): id is not a live FRONTIER.
  Status removeFrontier(NodeId id);
  /// Node correction's check of target against descriptor D taken at position_W (VIS-4). Error: target is not
  /// live, position_W is not finite, or D does not fit the graph.
  Result<TargetCheck> checkTarget(NodeId target, const Vec3& position_W, const Descriptor& D) const;
  /// True when a waypoint other than except within redundancy_range of p (d_max when 0) sees p with a Clear
  /// sight line (the redundancy filter, GRAPH-11).
  bool observedByWaypoints(const Vec3& p, NodeId except) const;
  /// True when a live node lies within its spacing of p (spacingOf) and waypoint w's own descriptor Dw (its
  /// packed one, unpacked) does not show it behind an obstacle (thin sight line from w BlockedByObstacle): the
  /// spacing filter of a visit (GRAPH-11).
  bool crowdedFrom(const Node& w, const Descriptor& Dw, const Vec3& p) const;
  /// How near a candidate may come to node n: min_node_spacing, or for a FRONTIER the larger of it and
  /// min_frontier_spacing (GRAPH-11).
  double spacingOf(const Node& n) const;
  /// The larger of min_node_spacing and min_frontier_spacing: the farthest any node crowds a candidate.
  double frontierSpacing() const;

  /// The node with this id, or nullptr if it never existed or was removed.
  const Node* find(NodeId id) const;
  /// GRAPH-3: N^f_adj, the live node id's neighbours that are FRONTIER nodes, ascending; computed, never stored.
  std::vector<NodeId> frontierNeighbours(NodeId id) const;
  /// GRAPH-2: the cost of the edge between live nodes a and b, ‖P_a − P_b‖ in metres, the same from either end.
  double edgeCost(NodeId a, NodeId b) const;
  /// The start node, if added.
  NodeId start() const { return start_; }
  /// The waypoint visited last (the start before any visit).
  NodeId lastWaypoint() const { return last_waypoint_; }
  /// Live node ids, ascending.
  std::vector<NodeId> nodeIds() const;
  /// Live frontier ids, ascending.
  std::vector<NodeId> frontierIds() const;
  /// Where the removed nodes were (for plots), in id order.
  std::vector<Vec3> removedPositions() const;
  /// Live nodes within radius of p, ascending (spatial index).
  std::vector<NodeId> nodesWithin(const Vec3& p, double radius) const;

  /// Live nodes: waypointCount() + frontierCount() (GRAPH-8).
  std::size_t nodeCount() const { return waypoints_ + frontiers_; }
  /// Live WAYPOINT nodes.
  std::size_t waypointCount() const { return waypoints_; }
  /// Live FRONTIER nodes.
  std::size_t frontierCount() const { return frontiers_; }
  /// Undirected edges (each stored as two half-edges).
  std::size_t edgeCount() const { return edges_; }
  /// Nodes removed so far (all of them frontiers).
  std::size_t removedCount() const { return removed_; }
  /// Ids handed out so far (live and removed).
  std::size_t idCount() const { return nodes_.size(); }
  /// The configuration it was created with.
  const GraphConfig& config() const { return cfg_; }
  /// The sector borders of its n sectors, for sight-line checks against its descriptors.
  const SectorGeometry& geometry() const { return geometry_; }
  /// Bytes held by the graph (capacities of every container it owns); O(nodes).
  std::size_t bytes() const;
  /// Advances with every successful mutation, never with a refused one (GRAPH-10): bytes() and the structure
  /// change only when it does.
  std::uint64_t revision() const { return revision_; }

  /// GRAPH-1..GRAPH-8: checks every invariant through contracts; run after each mutation in checked builds.
  void checkInvariants() const;
  /// Structural equality: the same nodes, edges, counts and index (neither config() nor revision() is compared).
  bool operator==(const TopoGraph& other) const;

  /// Its state for a checkpoint (CKPT-3): every node slot (removed ones included) with its type, position,
  /// descriptor, edges, parent and capacities, the start, the last waypoint, the revision and the spatial index.
  /// The config is not written: the reader is given it.
  void saveState(StateWriter& out) const;
  /// The graph saveState wrote, made with cfg. Error (the node and the clause named) when the bytes are cut short
  /// or do not make a graph that keeps GRAPH-1 .. GRAPH-9 under cfg (CKPT-3).
  static Result<TopoGraph> loadState(StateReader& in, const GraphConfig& cfg);

 private:
  /// The live nodes reached from the start along edges, the start included (GRAPH-5); the start must be valid.
  std::size_t reachedFromStart() const;
  // The invariants of checkInvariants as an Error instead of a contract failure, for bytes from outside.
  Status checkLoaded() const;
  explicit TopoGraph(const GraphConfig& cfg);
  Status checkDescriptor(const Descriptor& D, const char* where) const;
  Status checkPosition(const Vec3& p, const char* where) const;
  Node* live(NodeId id);
  NodeId newNode(NodeType type, const Vec3& p, NodeId parent);
  void addEdge(NodeId a, NodeId b);
  void grow(Node& waypoint, VisitReport& report);
  void revive(NodeId visited, const Vec3& vacated, VisitReport& report);
  void afterMutation();
  // GRAPH-10: the counts an error path must leave as they were.
  struct Shape {
    std::size_t ids, waypoints, frontiers, edges, removed, indexed;
    NodeId start;
    std::uint64_t revision;
    bool operator==(const Shape&) const = default;
  };
  Shape shape() const;
  Error refuse(const Shape& before, Error error) const;

  GraphConfig cfg_;
  SectorGeometry geometry_;
  std::vector<Node> nodes_;  // indexed by id; removed nodes stay as tombstones (alive_ false)
  std::vector<bool> alive_;
  std::vector<Vec3> offered_;  // where reopen() placed frontiers, in order (OPEN-3: each place once)
  SpatialHash index_;
  NodeId start_, last_waypoint_;
  std::size_t waypoints_ = 0, frontiers_ = 0, edges_ = 0, removed_ = 0;
  std::uint64_t revision_ = 0;  // advanced by afterMutation
};

}  // namespace omnitopo
