#include "omnitopo/harness/ros/markers.h"

namespace omnitopo::harness::ros1 {

namespace {

visualization_msgs::Marker base(const std::string& ns, int type, const ros::Time& stamp, const std::string& frame,
                                float r, float g, float b, double scale) {
  visualization_msgs::Marker m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = 0;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = scale;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = 1.0F;
  return m;
}

geometry_msgs::Point pt(const Vec3& p) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = p.z();
  return q;
}

}  // namespace

visualization_msgs::MarkerArray markersOf(const MarkerScene& s, const TimeBase& time, const std::string& frame) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray out;
  const ros::Time stamp = time.toRos(s.stamp_s);
  auto waypoints = base("graph_waypoints", Marker::SPHERE_LIST, stamp, frame, 0.1F, 0.6F, 1.0F, 0.25);
  for (const Vec3& p : s.waypoints) waypoints.points.push_back(pt(p));
  auto frontiers = base("frontiers", Marker::SPHERE_LIST, stamp, frame, 1.0F, 0.5F, 0.0F, 0.3);
  for (const Vec3& p : s.frontiers) frontiers.points.push_back(pt(p));
  auto edges = base("graph_edges", Marker::LINE_LIST, stamp, frame, 0.6F, 0.6F, 0.6F, 0.03);
  for (const auto& [a, b] : s.edges) {
    edges.points.push_back(pt(a));
    edges.points.push_back(pt(b));
  }
  auto fan = base("descriptor_fan", Marker::LINE_LIST, stamp, frame, 0.2F, 0.9F, 0.3F, 0.01);
  for (const Vec3& e : s.fan_ends) {
    fan.points.push_back(pt(s.vehicle_W));
    fan.points.push_back(pt(e));
  }
  auto box = base("local_grid_window", Marker::LINE_LIST, stamp, frame, 0.8F, 0.8F, 0.2F, 0.02);
  if (!s.grid_window.isEmpty()) {
    const Vec3 lo = s.grid_window.min(), hi = s.grid_window.max();
    for (int along = 0; along < 3; ++along)
      for (int k = 0; k < 4; ++k) {
        // The 4 edges parallel to axis `along`: the other two axes at their low or high value.
        Vec3 a, b;
        for (int d = 0, bit = 0; d < 3; ++d) {
          if (d == along) {
            a[d] = lo[d];
            b[d] = hi[d];
          } else {
            a[d] = b[d] = ((k >> bit++) & 1) ? hi[d] : lo[d];
          }
        }
        box.points.push_back(pt(a));
        box.points.push_back(pt(b));
      }
  }
  auto cells = base("local_grid_cells", Marker::CUBE_LIST, stamp, frame, 0.9F, 0.2F, 0.2F, s.grid_resolution);
  cells.color.a = 0.6F;
  for (const Vec3& c : s.grid_cells) cells.points.push_back(pt(c));
  auto traj = base("trajectory", Marker::LINE_STRIP, stamp, frame, 1.0F, 0.1F, 0.8F, 0.04);
  for (const Vec3& p : s.trajectory) traj.points.push_back(pt(p));
  for (auto* m : {&waypoints, &frontiers, &edges, &fan, &box, &cells, &traj})
    if (!m->points.empty()) out.markers.push_back(*m);
  return out;
}

}  // namespace omnitopo::harness::ros1
