#include "omnitopo/core/openings.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "omnitopo/core/sector_math.h"
#include "omnitopo/core/topo_graph.h"

namespace omnitopo {

namespace {
bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// Each waypoint's descriptor unpacked once per check (a packed one has no random access).
class Unpacked {
 public:
  explicit Unpacked(const TopoGraph& g) : g_(g) {}
  const Descriptor& of(NodeId id) {
    auto it = cache_.find(id.value);
    if (it == cache_.end()) it = cache_.emplace(id.value, g_.find(id)->descriptor.unpack()).first;
    return it->second;
  }

 private:
  const TopoGraph& g_;
  std::unordered_map<std::uint32_t, Descriptor> cache_;
};

bool seenBy(const TopoGraph& g, Unpacked& unpacked, const Vec3& p, NodeId except, double shell) {
  const DescriptorConfig& dc = g.config().descriptor;
  for (NodeId o : g.nodesWithin(p, dc.d_max)) {
    const Node* on = g.find(o);
    if (o == except || on->type != NodeType::Waypoint) continue;
    if (!(std::abs(p.z() - on->position_W.z()) < 0.5 * dc.height)) continue;
    const double dx = p.x() - on->position_W.x(), dy = p.y() - on->position_W.y();
    const double rho = std::hypot(dx, dy);
    if (rho >= dc.d_max) continue;
    if (rho == 0.0) return true;
    const Descriptor& D = unpacked.of(o);
    const double d = D[sector_math::exactSector(dx, dy, D.size())];
    if (rho < d || (d < D.dMax() && rho <= d + shell)) return true;
  }
  return false;
}

// The probes of one waypoint's open borders (OPEN-1), before the seen and bounds filters.
std::vector<Probe> probesOf(const Node& w, const Descriptor& D, const OpeningConfig& cfg, double max_interval_deg) {
  const int n = D.size();
  const double width = D.sectorWidthRad();
  const double d_max = D.dMax();
  std::vector<Probe> out;
  auto at = [&](double bearing, double r) {
    return Vec3(w.position_W.x() + r * std::cos(bearing), w.position_W.y() + r * std::sin(bearing), w.position_W.z());
  };
  int group = 0;
  // Empty runs, walked from a sector with a return so that a run through sector 0 stays whole; a run is one
  // border per max_interval_deg of sectors from its first (not FRONT-4's near-equal parts). A run is an opening
  // only when the gap it shows at its nearer bounding return is wide enough for the body (2 · clearance): not a
  // slit between two pillars.
  const int max_sectors = std::max(1, static_cast<int>(std::floor(max_interval_deg * n / 360.0 + 1e-9)));
  int anchor = -1;
  for (int j = 0; j < n && anchor < 0; ++j)
    if (!D.isEmptySector(j)) anchor = j;
  for (int step = 1; step <= n; ++step) {
    const int first = anchor < 0 ? step - 1 : (anchor + step) % n;
    if (!D.isEmptySector(first) || (anchor >= 0 && D.isEmptySector((first - 1 + n) % n))) continue;
    int length = 0;
    while (length < n && D.isEmptySector((first + length) % n)) ++length;
    if (anchor >= 0) {
      const double bound = std::min(D[(first - 1 + n) % n], D[(first + length) % n]);
      if (2.0 * bound * std::sin(std::min(0.5 * length * width, 0.5 * std::numbers::pi)) < 2.0 * cfg.clearance)
        continue;
    }
    for (int k = 0; k < length; ++k) {
      if (k > 0 && k % max_sectors == 0) ++group;
      out.push_back({w.id, group, at((first + k + 0.5) * width, d_max + cfg.margin)});
    }
    ++group;
    if (anchor < 0) break;
  }
  // Shadows of depth jumps: behind the nearer sector, along the border it shares with the farther one.
  for (int j = 0; j < n && n > 1; ++j) {
    const int k = (j + 1) % n;
    const double dj = D[j], dk = D[k];
    if (std::abs(dj - dk) <= cfg.min_jump) continue;
    const bool j_near = dj < dk;
    const double border = k == 0 ? n * width : k * width;  // border between sectors j and k
    const double bearing = border + (j_near ? -0.25 : 0.25) * width;
    const double near = std::min(dj, dk), far = std::min(std::max(dj, dk), d_max);
    // One probe, just behind the nearer side's edge: deeper ones along a wall seen at a grazing angle would lie
    // inside that wall, where nothing is ever seen.
    if (near + cfg.margin <= far - cfg.margin) out.push_back({w.id, group++, at(bearing, near + cfg.margin)});
  }
  return out;
}
}  // namespace

Status OpeningConfig::validate() const {
  if (!inRange(margin, 1e-3, 10.0)) return Error{"must be in (0, 10] metres", "graph.openings.margin"};
  if (!inRange(shell, 0.0, 10.0) || shell >= margin)
    return Error{"must be in [0, 10] metres and below margin", "graph.openings.shell"};
  if (!inRange(clearance, 0.0, 10.0)) return Error{"must be in [0, 10] metres", "graph.openings.clearance"};
  if (!inRange(aim_beyond, 0.0, 10.0)) return Error{"must be in [0, 10] metres", "graph.openings.aim_beyond"};
  if (!inRange(depth, 0.0, 10.0)) return Error{"must be in [0, 10] metres", "graph.openings.depth"};
  if (!std::isfinite(min_jump) || min_jump < 2.0 * margin)
    return Error{"must be finite and at least 2 x margin", "graph.openings.min_jump"};
  return Ok{};
}

bool seenByOtherWaypoint(const TopoGraph& graph, const Vec3& p, NodeId except, double shell) {
  Unpacked unpacked(graph);
  return seenBy(graph, unpacked, p, except, shell);
}

std::vector<Probe> unseenOpenings(const TopoGraph& graph, const OpeningConfig& cfg) {
  OMNITOPO_EXPECTS("OPEN-4", cfg.validate().ok());
  const GraphConfig& gc = graph.config();
  Unpacked unpacked(graph);
  std::vector<Probe> out;
  for (NodeId id : graph.nodeIds()) {
    const Node& w = *graph.find(id);
    if (w.type != NodeType::Waypoint) continue;
    for (const Probe& p : probesOf(w, unpacked.of(id), cfg, gc.frontier.max_interval_deg)) {
      if (gc.bounds && !gc.bounds->contains(p.position_W)) continue;
      if (seenBy(graph, unpacked, p.position_W, id, cfg.shell)) continue;
      // The unseen space must reach `depth` further out, or it is a sliver behind a trunk that other views
      // around it have seen.
      const Vec3 out_dir = Vec3(p.position_W.x() - w.position_W.x(), p.position_W.y() - w.position_W.y(), 0.0);
      const Vec3 deep = p.position_W + cfg.depth * out_dir / out_dir.norm();
      if (!seenBy(graph, unpacked, deep, id, cfg.shell)) out.push_back(p);
    }
  }
  OMNITOPO_ENSURES("OPEN-2", std::is_sorted(out.begin(), out.end(), [](const Probe& a, const Probe& b) {
                     return a.waypoint != b.waypoint ? a.waypoint < b.waypoint : a.group < b.group;
                   }));
#ifdef OMNITOPO_CHECKED
  for (const Probe& p : out) {
    const Node& w = *graph.find(p.waypoint);
    const Descriptor& D = unpacked.of(p.waypoint);
    const double dx = p.position_W.x() - w.position_W.x(), dy = p.position_W.y() - w.position_W.y();
    const int s = sector_math::exactSector(dx, dy, D.size());
    const double rho = std::hypot(dx, dy), expected = (D.isEmptySector(s) ? D.dMax() : D[s]) + cfg.margin;
    OMNITOPO_ENSURES("OPEN-1", p.position_W.z() == w.position_W.z() && std::abs(rho - expected) < 1e-6);
    OMNITOPO_ENSURES("OPEN-2", !gc.bounds || gc.bounds->contains(p.position_W));
    OMNITOPO_ENSURES("OPEN-2", !seenByOtherWaypoint(graph, p.position_W, p.waypoint, cfg.shell));
  }
#endif
  return out;
}

Result<ReopenReport> TopoGraph::reopen() {
  const Shape before = shape();
  if (!start_.valid()) return refuse(before, Error{"there is no start yet", "graph.start"});
  const OpeningConfig& oc = cfg_.openings;
  const std::vector<Probe> probes = unseenOpenings(*this, oc);
  const std::vector<Vec3> removed = removedPositions();
  // Toward any bearing, with the body's clearance and a thin sight line: the point in the waypoint's free
  // space nearest to the unseen probe (a door seen at an angle leaves no body-wide straight corridor through it).
  FrontierConfig placement = cfg_.frontier;
  placement.clearance = oc.clearance;
  placement.max_shift_deg = 90.0;
  const VisibilityConfig sight = cfg_.visibility.thin();
  ReopenReport report;
  for (std::size_t first = 0; first < probes.size();) {
    std::size_t last = first;
    while (last + 1 < probes.size() && probes[last + 1].waypoint == probes[first].waypoint &&
           probes[last + 1].group == probes[first].group)
      ++last;
    const Probe& aim = probes[first + (last - first) / 2];  // the middle of the unseen part of the border
    first = last + 1;
    ++report.openings;
    const NodeId wid = aim.waypoint;
    const Descriptor Dw = nodes_[wid.value].descriptor.unpack();
    const Vec3 origin = nodes_[wid.value].position_W;
    Eigen::Vector2d toward(aim.position_W.x() - origin.x(), aim.position_W.y() - origin.y());
    toward *= (toward.norm() + oc.aim_beyond) / toward.norm();  // |toward| ≥ margin > 0
    const auto placed = placeWithClearance(Dw, geometry_, toward, cfg_.descriptor.height, placement, sight);
    const Vec3 p = placed ? Vec3(origin.x() + placed->x(), origin.y() + placed->y(), origin.z()) : origin;
    if (!placed || (cfg_.bounds && !cfg_.bounds->contains(p))) {
      ++report.dropped_placement;
      continue;
    }
    const auto near = [&](const Vec3& r) { return (r - p).norm() < cfg_.min_node_spacing; };
    if (std::any_of(removed.begin(), removed.end(), near) || std::any_of(offered_.begin(), offered_.end(), near)) {
      ++report.dropped_tried;
      continue;
    }
    if (crowdedFrom(nodes_[wid.value], Dw, p)) {
      ++report.dropped_spacing;
      continue;
    }
    const NodeId f = newNode(NodeType::Frontier, p, wid);
    addEdge(wid, f);
    offered_.push_back(p);
    report.added.push_back(f);
  }
  if (!report.added.empty()) afterMutation();
#ifdef OMNITOPO_CHECKED
  for (NodeId f : report.added) {
    const Node& n = nodes_[f.value];
    OMNITOPO_ENSURES("OPEN-3", nodes_[n.parent.value].type == NodeType::Waypoint);
    OMNITOPO_ENSURES("OPEN-3", !cfg_.bounds || cfg_.bounds->contains(n.position_W));
    const auto near = [&](const Vec3& r) { return (r - n.position_W).norm() < cfg_.min_node_spacing; };
    OMNITOPO_ENSURES("OPEN-3", std::none_of(removed.begin(), removed.end(), near));
    const auto own = std::find(offered_.begin(), offered_.end(), n.position_W);
    OMNITOPO_ENSURES("OPEN-3", own != offered_.end() && std::none_of(offered_.begin(), own, near));
  }
#endif
  OMNITOPO_ENSURES("OPEN-3", report.openings == report.added.size() + report.dropped_placement +
                                                    report.dropped_spacing + report.dropped_tried);
  return report;
}

}  // namespace omnitopo
