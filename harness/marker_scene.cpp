#include "omnitopo/harness/marker_scene.h"

#include <cmath>
#include <set>
#include <tuple>

#include "omnitopo/core/descriptor.h"
#include "omnitopo/core/topo_graph.h"
#include "omnitopo/planner/local/local_grid.h"

namespace omnitopo::harness {

MarkerScene baseScene(const Frame& frame, const planner::Trajectory& trajectory, double planner_to_node_s) {
  MarkerScene s;
  s.stamp_s = frame.stamp_s + planner_to_node_s;
  s.vehicle_W = frame.T_W_B.translation();
  const double end = std::max(frame.stamp_s, trajectory.endTime());
  for (double t = frame.stamp_s;; t += 0.05) {
    s.trajectory.push_back(trajectory.position(std::min(t, end)));
    if (t >= end) break;
  }
  return s;
}

void addGraph(MarkerScene& s, const TopoGraph& g) {
  for (NodeId id : g.nodeIds()) {
    const Node& n = *g.find(id);
    (n.type == NodeType::Waypoint ? s.waypoints : s.frontiers).push_back(n.position_W);
    for (const Edge& e : n.adjacent)
      if (e.to > id) s.edges.emplace_back(n.position_W, g.find(e.to)->position_W);
  }
}

void addFan(MarkerScene& s, const Descriptor& D) {
  if (D.empty()) return;
  const double step = 2.0 * M_PI / D.size();
  for (int j = 0; j < D.size(); ++j) {
    const double a = (j + 0.5) * step;
    s.fan_ends.push_back(s.vehicle_W + static_cast<double>(D[j]) * Vec3(std::cos(a), std::sin(a), 0.0));
  }
}

void addLocalGrid(MarkerScene& s, const planner::LocalGridConfig& cfg, const Frame& f) {
  const Vec3 c = f.T_W_B.translation();
  const Vec3 half(0.5 * cfg.size_xy, 0.5 * cfg.size_xy, 0.5 * cfg.size_z);
  s.grid_window = Eigen::AlignedBox3d(c - half, c + half);
  s.grid_resolution = cfg.resolution;
  std::set<std::tuple<long, long, long>> seen;
  for (const Point3f& q : f.points_B) {
    const Vec3 p = f.T_W_B * q.cast<double>();
    if (!s.grid_window.contains(p)) continue;
    const long i = std::lround(std::floor(p.x() / cfg.resolution)), j = std::lround(std::floor(p.y() / cfg.resolution)),
               k = std::lround(std::floor(p.z() / cfg.resolution));
    if (!seen.insert({i, j, k}).second) continue;
    s.grid_cells.push_back(
        (Vec3(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)) + Vec3::Constant(0.5)) *
        cfg.resolution);
  }
}

}  // namespace omnitopo::harness
