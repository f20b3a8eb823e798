#include "omnitopo/core/topo_graph.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

namespace omnitopo {

namespace {
std::string idText(NodeId id) { return "node " + std::to_string(id.value); }
double distance(const Vec3& a, const Vec3& b) { return (a - b).norm(); }
}  // namespace

GraphConfig GraphConfig::paperLiteral() {
  GraphConfig c;
  c.descriptor.min_support = 1;
  c.frontier = FrontierConfig::paperLiteral();
  c.visibility.rule = SightRule::Window;
  c.min_node_spacing = 0.0;
  c.min_frontier_spacing = 0.0;
  c.openings.enabled = false;
  return c;
}

Status GraphConfig::validate() const {
  if (Status s = descriptor.validate(); !s) return s;
  if (Status s = frontier.validate(); !s) return s;
  if (Status s = visibility.validate(); !s) return s;
  if (!std::isfinite(min_node_spacing) || min_node_spacing < 0.0 || min_node_spacing > descriptor.d_max)
    return Error{"must be in [0, d_max] metres, got " + std::to_string(min_node_spacing), "graph.min_node_spacing"};
  if (!std::isfinite(min_frontier_spacing) || min_frontier_spacing < 0.0 || min_frontier_spacing > descriptor.d_max)
    return Error{"must be in [0, d_max] metres, got " + std::to_string(min_frontier_spacing),
                 "graph.min_frontier_spacing"};
  if (!std::isfinite(redundancy_range) || redundancy_range < 0.0 || redundancy_range > descriptor.d_max)
    return Error{"must be in [0, d_max] metres (0: d_max), got " + std::to_string(redundancy_range),
                 "graph.redundancy_range"};
  if (Status s = openings.validate(); !s) return s;
  if (bounds &&
      (!bounds->min.allFinite() || !bounds->max.allFinite() || !(bounds->min.array() < bounds->max.array()).all()))
    return Error{"min must be finite and below max on every axis", "graph.bounds"};
  return Ok{};
}

TopoGraph::TopoGraph(const GraphConfig& cfg)
    : cfg_(cfg), geometry_(cfg.descriptor.sectorCount()), index_(cfg.descriptor.d_max) {}

Result<TopoGraph> TopoGraph::create(const GraphConfig& cfg) {
  if (Status s = cfg.validate(); !s) return s.error();
  return TopoGraph(cfg);
}

Status TopoGraph::checkDescriptor(const Descriptor& D, const char* where) const {
  if (D.size() != geometry_.size())
    return Error{
        "descriptor has " + std::to_string(D.size()) + " sectors, the graph needs " + std::to_string(geometry_.size()),
        where};
  if (D.dMax() != static_cast<float>(cfg_.descriptor.d_max))
    return Error{"descriptor d_max " + std::to_string(D.dMax()) + " differs from the graph's " +
                     std::to_string(cfg_.descriptor.d_max),
                 where};
  if (!D.entriesInRange()) return Error{"descriptor entries outside (0, d_max]", where};
  return Ok{};
}

Status TopoGraph::checkPosition(const Vec3& p, const char* where) const {
  if (!p.allFinite()) return Error{"position is not finite", where};
  return Ok{};
}

const Node* TopoGraph::find(NodeId id) const {
  if (!id.valid() || id.value >= nodes_.size() || !alive_[id.value]) return nullptr;
  return &nodes_[id.value];
}

Node* TopoGraph::live(NodeId id) { return const_cast<Node*>(std::as_const(*this).find(id)); }

NodeId TopoGraph::newNode(NodeType type, const Vec3& p, NodeId parent) {
  const NodeId id{static_cast<std::uint32_t>(nodes_.size())};
  Node n;
  n.id = id;
  n.type = type;
  n.position_W = p;
  n.parent = parent;
  // Grow the node table by a quarter rather than the library's doubling: its slack counts as graph memory.
  if (nodes_.size() == nodes_.capacity()) nodes_.reserve(nodes_.size() + nodes_.size() / 4 + 16);
  nodes_.push_back(std::move(n));
  alive_.push_back(true);
  index_.insert(id, p);
  (type == NodeType::Waypoint ? waypoints_ : frontiers_)++;
  return id;
}

void TopoGraph::addEdge(NodeId a, NodeId b) {
  Node& na = nodes_[a.value];
  Node& nb = nodes_[b.value];
  na.adjacent.insert(std::upper_bound(na.adjacent.begin(), na.adjacent.end(), Edge{b}), Edge{b});
  nb.adjacent.insert(std::upper_bound(nb.adjacent.begin(), nb.adjacent.end(), Edge{a}), Edge{a});
  ++edges_;
}

Result<VisitReport> TopoGraph::addStart(const Vec3& position_W, const Descriptor& D) {
  const Shape before = shape();
  if (start_.valid()) return refuse(before, Error{"the start node exists already", "graph.start"});
  if (Status s = checkPosition(position_W, "start"); !s) return refuse(before, s.error());
  if (Status s = checkDescriptor(D, "start"); !s) return refuse(before, s.error());
  const NodeId id = newNode(NodeType::Waypoint, position_W, NodeId{});
  nodes_[id.value].descriptor = PackedDescriptor::pack(D);
  start_ = id;
  VisitReport report;
  report.waypoint = id;
  grow(nodes_[id.value], report);
  last_waypoint_ = id;
  afterMutation();
  return report;
}

Result<VisitReport> TopoGraph::visit(NodeId id, const Vec3& position_W, const Descriptor& D) {
  const Shape before = shape();
  Node* n = live(id);
  if (!n) return refuse(before, Error{"no such node (never added, or removed)", idText(id)});
  if (n->type != NodeType::Frontier)
    return refuse(before, Error{"is a WAYPOINT already; only frontiers can be visited", idText(id)});
  if (Status s = checkPosition(position_W, "visit position"); !s) return refuse(before, s.error());
  if (Status s = checkDescriptor(D, "visit descriptor"); !s) return refuse(before, s.error());

  const Vec3 vacated = n->position_W;
  index_.erase(id, n->position_W);
  n->position_W = position_W;
  index_.insert(id, position_W);
  n->type = NodeType::Waypoint;
  n->descriptor = PackedDescriptor::pack(D);
  --frontiers_;
  ++waypoints_;
  VisitReport report;
  report.waypoint = id;
  grow(*n, report);
  revive(id, vacated, report);
  last_waypoint_ = id;
  afterMutation();
  return report;
}

double TopoGraph::edgeCost(NodeId a, NodeId b) const {
  const Node* na = find(a);
  const Node* nb = find(b);
  OMNITOPO_EXPECTS("GRAPH-2", na != nullptr && nb != nullptr);
#ifdef OMNITOPO_CHECKED
  OMNITOPO_EXPECTS("GRAPH-2", std::binary_search(na->adjacent.begin(), na->adjacent.end(), Edge{b}));
#endif
  return distance(na->position_W, nb->position_W);
}

std::vector<NodeId> TopoGraph::frontierNeighbours(NodeId id) const {
  const Node* n = find(id);
  OMNITOPO_EXPECTS("GRAPH-3", n != nullptr);
  std::vector<NodeId> out;
  for (const Edge& e : n->adjacent)
    if (nodes_[e.to.value].type == NodeType::Frontier) out.push_back(e.to);
  OMNITOPO_ENSURES("GRAPH-3", std::is_sorted(out.begin(), out.end()));
  return out;
}

bool TopoGraph::observedByWaypoints(const Vec3& p, NodeId except) const {
  const double range = cfg_.redundancy_range > 0.0 ? cfg_.redundancy_range : cfg_.descriptor.d_max;
  for (NodeId h : index_.within(p, range, [&](NodeId i) { return nodes_[i.value].position_W; })) {
    const Node& hn = nodes_[h.value];
    if (h == except || hn.type != NodeType::Waypoint) continue;
    if (sightLine(hn.descriptor.unpack(), geometry_, hn.position_W, p, cfg_.descriptor.height, cfg_.visibility) ==
        Sight::Clear)
      return true;
  }
  return false;
}

std::size_t TopoGraph::reachedFromStart() const {
  std::vector<bool> seen(nodes_.size(), false);
  std::deque<NodeId> queue{start_};
  seen[start_.value] = true;
  std::size_t reached = 1;
  while (!queue.empty()) {
    const NodeId cur = queue.front();
    queue.pop_front();
    for (const Edge& e : nodes_[cur.value].adjacent)
      if (!seen[e.to.value]) {
        seen[e.to.value] = true;
        ++reached;
        queue.push_back(e.to);
      }
  }
  return reached;
}

double TopoGraph::frontierSpacing() const { return std::max(cfg_.min_node_spacing, cfg_.min_frontier_spacing); }

double TopoGraph::spacingOf(const Node& n) const {
  return n.type == NodeType::Frontier ? frontierSpacing() : cfg_.min_node_spacing;
}

bool TopoGraph::crowdedFrom(const Node& wn, const Descriptor& Dw, const Vec3& p) const {
  const double reach = frontierSpacing();
  if (reach <= 0.0) return false;
  const VisibilityConfig thin = cfg_.visibility.thin();
  for (NodeId o : index_.within(p, reach, [&](NodeId i) { return nodes_[i.value].position_W; })) {
    if (distance(nodes_[o.value].position_W, p) > spacingOf(nodes_[o.value])) continue;
    if (sightLine(Dw, geometry_, wn.position_W, nodes_[o.value].position_W, cfg_.descriptor.height, thin) !=
        Sight::BlockedByObstacle)
      return true;
  }
  return false;
}

void TopoGraph::grow(Node& waypoint_ref, VisitReport& report) {
  const NodeId wid = waypoint_ref.id;
  std::optional<double> prev_heading;
  if (last_waypoint_.valid() && last_waypoint_ != wid) {
    const Vec3 d = nodes_[last_waypoint_.value].position_W - waypoint_ref.position_W;
    if (d.head<2>().norm() > 0.0) prev_heading = std::atan2(d.y(), d.x());
  }
  // Every decision reads the packed descriptor, as every later reader of this waypoint will (DESC-8).
  const Descriptor Dw = waypoint_ref.descriptor.unpack();
  report.candidates = frontierCandidates(Dw, geometry_, waypoint_ref.position_W, prev_heading, cfg_.descriptor.height,
                                         cfg_.frontier, cfg_.visibility);
  auto positionOf = [&](NodeId i) { return nodes_[i.value].position_W; };
  for (const Candidate& c : report.candidates.candidates) {
    if (cfg_.bounds && !cfg_.bounds->contains(c.position_W)) {
      ++report.dropped_bounds;
      continue;
    }
    if (crowdedFrom(nodes_[wid.value], Dw, c.position_W)) {
      ++report.dropped_spacing;
      continue;
    }
    if (observedByWaypoints(c.position_W, wid)) {
      ++report.dropped_observed;
      continue;
    }
    const NodeId f = newNode(NodeType::Frontier, c.position_W, wid);
    addEdge(wid, f);
    report.added.push_back(f);
  }
  // newNode may have grown nodes_: refer to the waypoint by id from here on.
  const Node& w = nodes_[wid.value];
  const Vec3 origin = w.position_W;
  for (NodeId other : index_.within(origin, cfg_.descriptor.d_max, positionOf)) {
    if (other == wid) continue;
    const auto& adj = nodes_[wid.value].adjacent;
    if (std::binary_search(adj.begin(), adj.end(), Edge{other})) continue;
    if (sightLine(Dw, geometry_, origin, nodes_[other.value].position_W, cfg_.descriptor.height, cfg_.visibility) ==
        Sight::Clear) {
      addEdge(wid, other);
      report.connected.push_back(other);
    }
  }
#ifdef OMNITOPO_CHECKED
  for (NodeId f : report.added) {
    OMNITOPO_ENSURES("GRAPH-11", !observedByWaypoints(nodes_[f.value].position_W, wid));
    const double reach = frontierSpacing();
    for (NodeId o : index_.within(nodes_[f.value].position_W, reach, positionOf))
      OMNITOPO_ENSURES(
          "GRAPH-11",
          o.value >= f.value ||
              distance(nodes_[o.value].position_W, nodes_[f.value].position_W) > spacingOf(nodes_[o.value]) ||
              (o != wid && sightLine(Dw, geometry_, origin, nodes_[o.value].position_W, cfg_.descriptor.height,
                                     cfg_.visibility.thin()) == Sight::BlockedByObstacle));
    OMNITOPO_ENSURES("GRAPH-11", !cfg_.bounds || cfg_.bounds->contains(nodes_[f.value].position_W));
  }
  for (NodeId other : report.connected) {
    const Node& w2 = nodes_[wid.value];
    OMNITOPO_ENSURES("GRAPH-12", sightLine(Dw, geometry_, w2.position_W, nodes_[other.value].position_W,
                                           cfg_.descriptor.height, cfg_.visibility) == Sight::Clear);
    OMNITOPO_ENSURES("GRAPH-12", distance(w2.position_W, nodes_[other.value].position_W) < cfg_.descriptor.d_max);
  }
#endif
}

void TopoGraph::revive(NodeId visited, const Vec3& vacated, VisitReport& report) {
  const double spacing = frontierSpacing();
  if (spacing <= cfg_.min_node_spacing) return;
  auto positionOf = [&](NodeId i) { return nodes_[i.value].position_W; };
  // Only a waypoint within d_max of a candidate can have given it.
  for (NodeId o : index_.within(vacated, cfg_.descriptor.d_max + spacing, positionOf)) {
    if (o == visited || nodes_[o.value].type != NodeType::Waypoint) continue;
    const Vec3 origin = nodes_[o.value].position_W;
    const Descriptor Do = nodes_[o.value].descriptor.unpack();
    const CandidateSet again =
        frontierCandidates(Do, geometry_, origin, std::nullopt, cfg_.descriptor.height, cfg_.frontier, cfg_.visibility);
    for (const Candidate& c : again.candidates) {
      const double d = distance(c.position_W, vacated);
      // Beyond the frontier's spacing it kept nothing out; within min_node_spacing lies the frontier itself,
      // which its visit replaced (node correction may have moved it off an obstacle).
      if (d > spacing || d < cfg_.min_node_spacing) continue;
      if ((cfg_.bounds && !cfg_.bounds->contains(c.position_W)) || crowdedFrom(nodes_[o.value], Do, c.position_W) ||
          observedByWaypoints(c.position_W, o))
        continue;
      const NodeId f = newNode(NodeType::Frontier, c.position_W, o);
      addEdge(o, f);
      report.revived.push_back(f);
    }
  }
#ifdef OMNITOPO_CHECKED
  for (NodeId f : report.revived) {
    const Node& n = nodes_[f.value];
    const double d = distance(n.position_W, vacated);
    OMNITOPO_ENSURES("GRAPH-13", d >= cfg_.min_node_spacing && d <= spacing);
    OMNITOPO_ENSURES("GRAPH-13", nodes_[n.parent.value].type == NodeType::Waypoint && n.parent != visited);
    OMNITOPO_ENSURES("GRAPH-13", !observedByWaypoints(n.position_W, n.parent));
    OMNITOPO_ENSURES("GRAPH-13", !cfg_.bounds || cfg_.bounds->contains(n.position_W));
  }
#endif
}

Result<NodeId> TopoGraph::addFrontier(const Vec3& position_W, NodeId parent) {
  const Shape before = shape();
  const Node* p = find(parent);
  if (!p) return refuse(before, Error{"parent does not exist (never added, or removed)", idText(parent)});
  if (p->type != NodeType::Waypoint) return refuse(before, Error{"parent must be a WAYPOINT", idText(parent)});
  if (Status s = checkPosition(position_W, "frontier position"); !s) return refuse(before, s.error());
  const NodeId id = newNode(NodeType::Frontier, position_W, parent);
  addEdge(parent, id);
  afterMutation();
  return id;
}

Status TopoGraph::connect(NodeId a, NodeId b) {
  const Shape before = shape();
  const Node* na = find(a);
  const Node* nb = find(b);
  if (!na) return refuse(before, Error{"no such node (never added, or removed)", idText(a)});
  if (!nb) return refuse(before, Error{"no such node (never added, or removed)", idText(b)});
  if (a == b) return refuse(before, Error{"an edge needs two distinct nodes", idText(a)});
  if (std::any_of(na->adjacent.begin(), na->adjacent.end(), [&](const Edge& e) { return e.to == b; }))
    return refuse(before, Error{"already joined to " + idText(b), idText(a)});
  addEdge(a, b);
  afterMutation();
  return Ok{};
}

Status TopoGraph::removeFrontier(NodeId id) {
  const Shape before = shape();
  Node* n = live(id);
  if (!n) return refuse(before, Error{"no such node (never added, or removed)", idText(id)});
  if (n->type != NodeType::Frontier) return refuse(before, Error{"only FRONTIER nodes can be removed", idText(id)});
  for (const Edge& e : n->adjacent) {
    Node& other = nodes_[e.to.value];
    other.adjacent.erase(
        std::remove_if(other.adjacent.begin(), other.adjacent.end(), [&](const Edge& x) { return x.to == id; }),
        other.adjacent.end());
    --edges_;
  }
  index_.erase(id, n->position_W);
  n->adjacent = {};
  alive_[id.value] = false;
  --frontiers_;
  ++removed_;
  afterMutation();
  return Ok{};
}

Result<TargetCheck> TopoGraph::checkTarget(NodeId target, const Vec3& position_W, const Descriptor& D) const {
  const Node* t = find(target);
  if (!t) return Error{"no such node (never added, or removed)", idText(target)};
  if (Status s = checkPosition(position_W, "check position"); !s) return s.error();
  if (Status s = checkDescriptor(D, "check descriptor"); !s) return s.error();
  const VisibilityConfig thin = cfg_.visibility.thin();
  const Sight sight = sightLine(D, geometry_, position_W, t->position_W, cfg_.descriptor.height, thin);
  // An invalid target has a real return nearer than the target plus the check's half-width.
  const double r = (t->position_W - position_W).head<2>().norm();
  OMNITOPO_ENSURES("VIS-4",
                   sight != Sight::BlockedByObstacle || std::any_of(D.ranges().begin(), D.ranges().end(), [&](float d) {
                     return d < D.dMax() && d < r + thin.corridor_half_width + 1e-9;
                   }));
  return sight == Sight::BlockedByObstacle ? TargetCheck::Invalid : TargetCheck::Valid;
}

std::vector<NodeId> TopoGraph::nodeIds() const {
  std::vector<NodeId> out;
  for (const Node& n : nodes_)
    if (alive_[n.id.value]) out.push_back(n.id);
  return out;
}

std::vector<NodeId> TopoGraph::frontierIds() const {
  std::vector<NodeId> out;
  for (const Node& n : nodes_)
    if (alive_[n.id.value] && n.type == NodeType::Frontier) out.push_back(n.id);
  return out;
}

std::vector<Vec3> TopoGraph::removedPositions() const {
  std::vector<Vec3> out;
  for (const Node& n : nodes_)
    if (!alive_[n.id.value]) out.push_back(n.position_W);
  return out;
}

std::vector<NodeId> TopoGraph::nodesWithin(const Vec3& p, double radius) const {
  return index_.within(p, radius, [&](NodeId i) { return nodes_[i.value].position_W; });
}

std::size_t TopoGraph::bytes() const {
  std::size_t b = sizeof(*this) + nodes_.capacity() * sizeof(Node) + alive_.capacity() / 8 + index_.bytes() +
                  geometry_.bytes() + offered_.capacity() * sizeof(Vec3);
  for (const Node& n : nodes_) b += n.adjacent.capacity() * sizeof(Edge) + n.descriptor.bytes();
  return b;
}

bool TopoGraph::operator==(const TopoGraph& o) const {
  return nodes_ == o.nodes_ && alive_ == o.alive_ && index_ == o.index_ && start_ == o.start_ &&
         last_waypoint_ == o.last_waypoint_ && waypoints_ == o.waypoints_ && frontiers_ == o.frontiers_ &&
         edges_ == o.edges_ && removed_ == o.removed_ && offered_ == o.offered_;
}

TopoGraph::Shape TopoGraph::shape() const {
  return {nodes_.size(), waypoints_, frontiers_, edges_, removed_, index_.size(), start_, revision_};
}

Error TopoGraph::refuse(const Shape& before, Error error) const {
  OMNITOPO_ENSURES("GRAPH-10", shape() == before);
  return error;
}

void TopoGraph::afterMutation() {
  ++revision_;
#ifdef OMNITOPO_CHECKED
  checkInvariants();
#endif
}

void TopoGraph::checkInvariants() const {
  std::size_t waypoints = 0, frontiers = 0, half_edges = 0, removed = 0;
  for (const Node& n : nodes_) {
    OMNITOPO_INVARIANT("GRAPH-6", n.id.value < nodes_.size() && &nodes_[n.id.value] == &n);
    if (!alive_[n.id.value]) {
      ++removed;
      OMNITOPO_INVARIANT("GRAPH-6", n.adjacent.empty() && n.type == NodeType::Frontier);
      OMNITOPO_INVARIANT("GRAPH-6", !index_.containsAt(n.id, n.position_W));
      continue;
    }
    (n.type == NodeType::Waypoint ? waypoints : frontiers)++;
    OMNITOPO_INVARIANT("GRAPH-9", n.position_W.allFinite());
    OMNITOPO_INVARIANT("GRAPH-7", index_.containsAt(n.id, n.position_W));
    if (n.type == NodeType::Waypoint)
      OMNITOPO_INVARIANT("GRAPH-4", n.descriptor.size() == geometry_.size() &&
                                        n.descriptor.dMax() == static_cast<float>(cfg_.descriptor.d_max) &&
                                        n.descriptor.unpack().entriesInRange());
    else
      OMNITOPO_INVARIANT("GRAPH-4", n.descriptor.empty());
    for (std::size_t k = 0; k < n.adjacent.size(); ++k) {
      const Edge& e = n.adjacent[k];
      OMNITOPO_INVARIANT("GRAPH-1", e.to != n.id);
      OMNITOPO_INVARIANT("GRAPH-1", k == 0 || n.adjacent[k - 1].to < e.to);
      const Node* other = find(e.to);
      OMNITOPO_INVARIANT("GRAPH-6", other != nullptr);
      const auto back =
          std::find_if(other->adjacent.begin(), other->adjacent.end(), [&](const Edge& x) { return x.to == n.id; });
      OMNITOPO_INVARIANT("GRAPH-1", back != other->adjacent.end());
      OMNITOPO_INVARIANT("GRAPH-2", edgeCost(n.id, e.to) == edgeCost(e.to, n.id));
      ++half_edges;
    }
    if (n.id != start_) {
      const Node* p = find(n.parent);
      OMNITOPO_INVARIANT("GRAPH-5", p != nullptr && p->type == NodeType::Waypoint);
      OMNITOPO_INVARIANT("GRAPH-5", std::any_of(n.adjacent.begin(), n.adjacent.end(),
                                                [&](const Edge& e) { return e.to == n.parent; }));
    }
  }
  OMNITOPO_INVARIANT("GRAPH-8", waypoints == waypoints_ && frontiers == frontiers_ && removed == removed_ &&
                                    half_edges == 2 * edges_ && index_.size() == waypoints + frontiers);
  OMNITOPO_INVARIANT("GRAPH-5", start_.valid() || nodes_.empty());
  if (!start_.valid()) return;
  OMNITOPO_INVARIANT("GRAPH-5", reachedFromStart() == waypoints + frontiers);
}

}  // namespace omnitopo
