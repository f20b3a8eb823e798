#include "omnitopo/planner/path_shortcut.h"

#include <algorithm>
#include <cmath>

#include "omnitopo/core/contract.h"

namespace omnitopo::planner {

namespace {

/// A waypoint of the path with its descriptor unpacked once for every line judged along the path.
struct Seer {
  Vec3 position_W;
  Descriptor D;
};

// Whether every sample of the line from a to b, at most step_m apart, is seen free by one of `seers`: its
// descriptor sees a clear corridor (the graph's visibility config) to the sample extended by the corridor's
// half-width away from the seer.
bool seenFree(const TopoGraph& graph, const Seer* first, const Seer* last, const Vec3& a, const Vec3& b,
              double step_m) {
  const GraphConfig& cfg = graph.config();
  const double reach = cfg.visibility.corridor_half_width;
  auto sees = [&](const Seer& s, const Vec3& p) {
    // The corridor to p covers a disc of its half-width around p only when it runs that far past p.
    Vec3 out = p - s.position_W;
    out.z() = 0.0;
    const double r = out.norm();
    const Vec3 q = r > 1e-9 ? Vec3(p + out * (reach / r)) : p;
    return sightLine(s.D, graph.geometry(), s.position_W, q, cfg.descriptor.height, cfg.visibility) == Sight::Clear;
  };
  const auto samples = static_cast<int>(std::ceil((b - a).norm() / step_m));
  for (int k = 0; k <= samples; ++k) {
    const Vec3 p = samples == 0 ? a : Vec3(a + (b - a) * (static_cast<double>(k) / samples));
    if (std::none_of(first, last, [&](const Seer& s) { return sees(s, p); })) return false;
  }
  return true;
}

}  // namespace

std::vector<std::size_t> flownStops(const TopoGraph& graph, const std::vector<Vec3>& points,
                                    const std::vector<NodeId>& nodes, const EdgeSet& blocked, double step_m) {
  OMNITOPO_EXPECTS("EXPL-7", !points.empty() && points.size() == nodes.size() && step_m > 0.0);
  // The path's waypoints in order, and for each point the number of them before it: the waypoints among
  // points[i..j] are seers[before[i] .. before[j + 1]).
  std::vector<Seer> seers;
  std::vector<std::size_t> before;
  std::vector<bool> is_waypoint;
  for (NodeId id : nodes) {
    before.push_back(seers.size());
    const Node* n = graph.find(id);
    is_waypoint.push_back(n && n->type == NodeType::Waypoint);
    if (is_waypoint.back()) seers.push_back({n->position_W, n->descriptor.unpack()});
  }
  before.push_back(seers.size());
  std::vector<std::size_t> stops{0};
  for (std::size_t j = 1; j + 1 < points.size(); ++j) {
    const std::size_t from = stops.back();
    const bool through =
        is_waypoint[j] && !(nodes[from].valid() && blocked.contains(nodes[from], nodes[j + 1])) &&
        seenFree(graph, seers.data() + before[from], seers.data() + before[j + 2], points[from], points[j + 1], step_m);
    if (!through) stops.push_back(j);
  }
  if (points.size() > 1) stops.push_back(points.size() - 1);
  OMNITOPO_ENSURES("EXPL-7", stops.front() == 0 && stops.back() == points.size() - 1 &&
                                 std::is_sorted(stops.begin(), stops.end()) &&
                                 std::adjacent_find(stops.begin(), stops.end()) == stops.end());
  return stops;
}

}  // namespace omnitopo::planner
