#include "planner/path_shortcut.h"

#include <algorithm>
#include <cmath>

#include "core/contract.h"

namespace omnitopo::planner {

bool seesLineFree(const TopoGraph& graph, const std::vector<const Node*>& seers, const Vec3& a, const Vec3& b,
                  double step_m) {
  OMNITOPO_EXPECTS("EXPL-7", step_m > 0.0 && std::all_of(seers.begin(), seers.end(), [](const Node* w) {
                               return w && w->type == NodeType::Waypoint;
                             }));
  const GraphConfig& cfg = graph.config();
  std::vector<Descriptor> D;
  D.reserve(seers.size());
  for (const Node* w : seers) D.push_back(w->descriptor.unpack());
  const double reach = cfg.visibility.corridor_half_width;
  auto seen = [&](std::size_t i, const Vec3& p) {
    // The corridor to p covers a disc of its half-width around p only when it runs that far past p.
    Vec3 out = p - seers[i]->position_W;
    out.z() = 0.0;
    const double r = out.norm();
    const Vec3 q = r > 1e-9 ? Vec3(p + out * (reach / r)) : p;
    return sightLine(D[i], graph.geometry(), seers[i]->position_W, q, cfg.descriptor.height, cfg.visibility) ==
           Sight::Clear;
  };
  const auto samples = static_cast<int>(std::ceil((b - a).norm() / step_m));
  for (int k = 0; k <= samples; ++k) {
    const Vec3 p = samples == 0 ? a : Vec3(a + (b - a) * (static_cast<double>(k) / samples));
    bool any = false;
    for (std::size_t i = 0; i < seers.size() && !any; ++i) any = seen(i, p);
    if (!any) return false;
  }
  return true;
}

std::vector<std::size_t> flownStops(const TopoGraph& graph, const std::vector<Vec3>& points,
                                    const std::vector<NodeId>& nodes, const EdgeSet& blocked, double step_m) {
  OMNITOPO_EXPECTS("EXPL-7", !points.empty() && points.size() == nodes.size() && step_m > 0.0);
  auto waypoint = [&](std::size_t k) {
    const Node* n = graph.find(nodes[k]);
    return n && n->type == NodeType::Waypoint ? n : nullptr;
  };
  std::vector<std::size_t> stops{0};
  for (std::size_t j = 1; j + 1 < points.size(); ++j) {
    const std::size_t from = stops.back();
    bool through = waypoint(j) && !(nodes[from].valid() && blocked.contains(nodes[from], nodes[j + 1]));
    if (through) {
      std::vector<const Node*> seers;
      for (std::size_t k = from; k <= j + 1; ++k)
        if (const Node* w = waypoint(k)) seers.push_back(w);
      through = seesLineFree(graph, seers, points[from], points[j + 1], step_m);
    }
    if (!through) stops.push_back(j);
  }
  if (points.size() > 1) stops.push_back(points.size() - 1);
  OMNITOPO_ENSURES("EXPL-7", stops.front() == 0 && stops.back() == points.size() - 1 &&
                                 std::is_sorted(stops.begin(), stops.end()) &&
                                 std::adjacent_find(stops.begin(), stops.end()) == stops.end());
  return stops;
}

}  // namespace omnitopo::planner
