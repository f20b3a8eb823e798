#include "omnitopo/harness/ros/conversions.h"

#include <cstring>

namespace omnitopo::harness::ros1 {

CloudView viewOf(const sensor_msgs::PointCloud2& msg) {
  CloudView v;
  v.height = msg.height;
  v.width = msg.width;
  v.point_step = msg.point_step;
  v.row_step = msg.row_step;
  v.is_bigendian = msg.is_bigendian != 0;
  v.fields.reserve(msg.fields.size());
  for (const sensor_msgs::PointField& f : msg.fields) v.fields.push_back({f.name, f.offset, f.datatype, f.count});
  v.data = msg.data.data();
  v.size = msg.data.size();
  return v;
}

DecodedCloud decodeCloud1(const sensor_msgs::PointCloud& msg) {
  DecodedCloud out;
  out.points.reserve(msg.points.size());
  for (const geometry_msgs::Point32& p : msg.points) {
    const Point3f q(p.x, p.y, p.z);
    if (q.allFinite())
      out.points.push_back(q);
    else
      ++out.non_finite;
  }
  return out;
}

OdometrySample sampleOf(const nav_msgs::Odometry& msg, const TimeBase& time) {
  OdometrySample s;
  s.stamp_s = time.toNode(msg.header.stamp);
  const auto& p = msg.pose.pose.position;
  const auto& q = msg.pose.pose.orientation;
  const Eigen::Quaterniond quat(q.w, q.x, q.y, q.z);
  s.T_W_B = Eigen::Isometry3d::Identity();
  // A quaternion far from unit length is refused by OdometryBuffer::add (its matrix is not a rotation).
  s.T_W_B.linear() = quat.toRotationMatrix();
  s.T_W_B.translation() = Vec3(p.x, p.y, p.z);
  const auto& v = msg.twist.twist.linear;
  s.v_W = s.T_W_B.linear() * Vec3(v.x, v.y, v.z);
  return s;
}

namespace {
template <class V>
void put(V& out, const Vec3& v) {
  out.x = v.x();
  out.y = v.y();
  out.z = v.z();
}
}  // namespace

quadrotor_msgs::PositionCommand positionCommandOf(const Setpoint& sp, const TimeBase& time, const std::string& frame) {
  quadrotor_msgs::PositionCommand m;
  m.header.stamp = time.toRos(sp.t_s);
  m.header.frame_id = frame;
  put(m.position, sp.p_W);
  put(m.velocity, sp.v_W);
  put(m.acceleration, sp.a_W);
  m.yaw = sp.yaw;
  m.yaw_dot = 0.0;
  m.trajectory_id = sp.trajectory_id;
  m.trajectory_flag = quadrotor_msgs::PositionCommand::TRAJECTORY_STATUS_READY;
  return m;
}

mavros_msgs::PositionTarget positionTargetOf(const Setpoint& sp, const TimeBase& time) {
  mavros_msgs::PositionTarget m;
  m.header.stamp = time.toRos(sp.t_s);
  m.coordinate_frame = mavros_msgs::PositionTarget::FRAME_LOCAL_NED;
  m.type_mask = mavros_msgs::PositionTarget::IGNORE_YAW_RATE;
  put(m.position, sp.p_W);
  put(m.velocity, sp.v_W);
  put(m.acceleration_or_force, sp.a_W);
  m.yaw = static_cast<float>(sp.yaw);
  m.yaw_rate = 0.0F;
  return m;
}

nav_msgs::Path pathOf(const planner::Trajectory& traj, double from_s, double planner_to_node_s, double step_s,
                      const TimeBase& time, const std::string& frame) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = time.toRos(from_s + planner_to_node_s);
  const double end = std::max(from_s, traj.endTime());
  for (double t = from_s;; t += step_s) {
    const double tt = std::min(t, end);
    geometry_msgs::PoseStamped ps;
    ps.header.frame_id = frame;
    ps.header.stamp = time.toRos(tt + planner_to_node_s);
    put(ps.pose.position, traj.position(tt));
    ps.pose.orientation.w = 1.0;
    path.poses.push_back(ps);
    if (tt >= end) break;
  }
  return path;
}

sensor_msgs::PointCloud2 cloudOf(const std::vector<Point3f>& points, const ros::Time& stamp, const std::string& frame) {
  sensor_msgs::PointCloud2 m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.height = 1;
  m.width = static_cast<std::uint32_t>(points.size());
  const char* names[3] = {"x", "y", "z"};
  for (std::uint32_t k = 0; k < 3; ++k) {
    sensor_msgs::PointField f;
    f.name = names[k];
    f.offset = 4 * k;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    m.fields.push_back(f);
  }
  m.is_bigendian = 0;
  m.point_step = 12;
  m.row_step = 12 * m.width;
  m.is_dense = 1;
  m.data.resize(static_cast<std::size_t>(m.row_step));
  for (std::size_t i = 0; i < points.size(); ++i) std::memcpy(m.data.data() + 12 * i, points[i].data(), 12);
  return m;
}

nav_msgs::Odometry odometryOf(const OdometrySample& s, const TimeBase& time, const std::string& world_frame,
                              const std::string& body_frame) {
  nav_msgs::Odometry m;
  m.header.stamp = time.toRos(s.stamp_s);
  m.header.frame_id = world_frame;
  m.child_frame_id = body_frame;
  put(m.pose.pose.position, Vec3(s.T_W_B.translation()));
  const Eigen::Quaterniond q(s.T_W_B.linear());
  m.pose.pose.orientation.w = q.w();
  m.pose.pose.orientation.x = q.x();
  m.pose.pose.orientation.y = q.y();
  m.pose.pose.orientation.z = q.z();
  put(m.twist.twist.linear, Vec3(s.T_W_B.linear().transpose() * s.v_W));
  return m;
}

}  // namespace omnitopo::harness::ros1
