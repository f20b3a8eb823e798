// The topological graph's checkpoint state (spec/checkpoint.md CKPT-3): written exactly, read back only when it keeps
// the graph's invariants, so that a resumed run holds every node of the interrupted one and nothing else.
#include <algorithm>
#include <string>

#include "omnitopo/core/topo_graph.h"

namespace omnitopo {

namespace {
std::string nodeName(std::size_t i) { return "node " + std::to_string(i); }
}  // namespace

void TopoGraph::saveState(StateWriter& out) const {
  out.u64(nodes_.capacity());
  out.u64(alive_.capacity());
  out.u64(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    out.flag(alive_[i]);
    out.u8(n.type == NodeType::Waypoint ? 1 : 0);
    out.vec3(n.position_W);
    out.u32(n.parent.value);
    // The quantized entries, packed again on reading: the coding is canonical (DESC-8), so the same bytes result.
    const Descriptor D = n.descriptor.unpack();
    out.vector(D.ranges(), [](StateWriter& w, float r) { w.f32(r); });
    out.vector(n.adjacent, [](StateWriter& w, const Edge& e) { w.u32(e.to.value); });
  }
  out.u32(start_.value);
  out.u32(last_waypoint_.value);
  out.u64(revision_);
  out.vector(offered_, [](StateWriter& w, const Vec3& p) { w.vec3(p); });
  index_.saveState(out);
}

Result<TopoGraph> TopoGraph::loadState(StateReader& in, const GraphConfig& cfg) {
  if (Status s = cfg.validate(); !s) return s.error();
  TopoGraph g(cfg);
  const std::uint64_t node_cap = in.u64("graph.capacity"), alive_cap = in.u64("graph.alive_capacity"),
                      count = in.u64("graph.nodes");
  if (!in.ok()) return in.error();
  // A node takes at least 50 bytes: flag, type, position, parent and two vector headers.
  if (count > in.remaining() / 50) {
    in.truncated(count, 50, "graph.nodes");
    return in.error();
  }
  if (node_cap < count || alive_cap < count || !in.spend(node_cap, sizeof(Node)) || !in.spend(alive_cap / 8, 1))
    return Error{"a graph of " + std::to_string(count) + " nodes (capacity " + std::to_string(node_cap) +
                     ") does not fit the checkpoint",
                 "checkpoint graph"};
  g.nodes_.reserve(static_cast<std::size_t>(node_cap));
  g.alive_.reserve(static_cast<std::size_t>(alive_cap));
  for (std::uint64_t i = 0; i < count; ++i) {
    Node n;
    n.id = NodeId{static_cast<std::uint32_t>(i)};
    const bool alive = in.flag("graph.alive");
    n.type = in.choice("graph.type", 2) == 1 ? NodeType::Waypoint : NodeType::Frontier;
    n.position_W = in.vec3("graph.position");
    n.parent = NodeId{in.u32("graph.parent")};
    std::vector<float> ranges;
    in.vector(ranges, "graph.descriptor", 4, [](StateReader& r, float& x) { x = r.f32("graph.descriptor"); });
    in.vector(n.adjacent, "graph.edges", 4, [](StateReader& r, Edge& e) { e.to = NodeId{r.u32("graph.edge")}; });
    if (!in.ok()) return in.error();
    if (!ranges.empty()) {
      auto D = Descriptor::fromRanges(std::move(ranges), static_cast<float>(cfg.descriptor.d_max));
      if (!D.ok()) return Error{D.error().message, "checkpoint graph " + nodeName(i) + " descriptor"};
      n.descriptor = PackedDescriptor::pack(D.value());
    }
    g.nodes_.push_back(std::move(n));
    g.alive_.push_back(alive);
  }
  g.start_ = NodeId{in.u32("graph.start")};
  g.last_waypoint_ = NodeId{in.u32("graph.last_waypoint")};
  g.revision_ = in.u64("graph.revision");
  in.vector(g.offered_, "graph.offered", 24, [](StateReader& r, Vec3& p) { p = r.vec3("graph.offered"); });
  g.index_.loadState(in);
  if (!in.ok()) return in.error();
  for (std::size_t i = 0; i < g.nodes_.size(); ++i) {
    if (!g.alive_[i]) {
      ++g.removed_;
      continue;
    }
    (g.nodes_[i].type == NodeType::Waypoint ? g.waypoints_ : g.frontiers_)++;
    g.edges_ += g.nodes_[i].adjacent.size();
  }
  g.edges_ /= 2;
  if (Status s = g.checkLoaded(); !s) return s.error();
  g.checkInvariants();
  OMNITOPO_ENSURES("CKPT-3", g.nodeCount() + g.removedCount() == g.idCount());
  return g;
}

Status TopoGraph::checkLoaded() const {
  const auto bad = [](std::size_t i, const char* clause, const std::string& what) {
    return Error{what + " (" + clause + ")", "checkpoint graph " + nodeName(i)};
  };
  std::size_t half_edges = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    if (!alive_[i]) {
      if (!n.adjacent.empty() || n.type != NodeType::Frontier || !n.descriptor.empty())
        return bad(i, "GRAPH-6", "a removed node must be a frontier without edges or descriptor");
      if (!n.position_W.allFinite() || index_.containsAt(n.id, n.position_W))
        return bad(i, "GRAPH-6", "a removed node must keep a finite position, out of the index");
      continue;
    }
    if (!n.position_W.allFinite()) return bad(i, "GRAPH-9", "position not finite");
    if (!index_.containsAt(n.id, n.position_W)) return bad(i, "GRAPH-7", "not in the index at its position");
    if (n.type == NodeType::Waypoint && n.descriptor.size() != geometry_.size())
      return bad(i, "GRAPH-4", "a waypoint's descriptor must have " + std::to_string(geometry_.size()) + " sectors");
    if (n.type == NodeType::Frontier && !n.descriptor.empty())
      return bad(i, "GRAPH-4", "a frontier holds no descriptor");
    for (std::size_t k = 0; k < n.adjacent.size(); ++k) {
      const NodeId to = n.adjacent[k].to;
      if (to == n.id || (k > 0 && !(n.adjacent[k - 1].to < to)))
        return bad(i, "GRAPH-1", "edges must be ascending, without loops");
      const Node* other = find(to);
      if (!other) return bad(i, "GRAPH-6", "an edge to a node that is not live");
      const auto& back = other->adjacent;
      if (!std::binary_search(back.begin(), back.end(), Edge{n.id})) return bad(i, "GRAPH-1", "an edge one way only");
      ++half_edges;
    }
    if (n.id != start_) {
      const Node* p = find(n.parent);
      if (!p || p->type != NodeType::Waypoint ||
          !std::binary_search(n.adjacent.begin(), n.adjacent.end(), Edge{n.parent}))
        return bad(i, "GRAPH-5", "its parent must be a live waypoint it is joined to");
    }
  }
  for (const Vec3& p : offered_)
    if (!p.allFinite()) return bad(0, "OPEN-3", "a place offered for an opening is not finite");
  if (index_.size() != waypoints_ + frontiers_) return bad(0, "GRAPH-8", "the index holds other nodes");
  if (half_edges % 2 != 0) return bad(0, "GRAPH-8", "an odd number of half-edges");
  if (nodes_.empty()) {
    if (start_.valid() || last_waypoint_.valid()) return bad(0, "GRAPH-5", "an empty graph has no start");
    return Ok{};
  }
  const Node* s = find(start_);
  const Node* w = find(last_waypoint_);
  if (!s || s->type != NodeType::Waypoint || !w || w->type != NodeType::Waypoint)
    return bad(start_.valid() ? start_.value : 0, "GRAPH-5", "the start and the last waypoint must be live waypoints");
  if (reachedFromStart() != waypoints_ + frontiers_)
    return bad(start_.value, "GRAPH-5", "not every node is reached from the start");
  return Ok{};
}

}  // namespace omnitopo
