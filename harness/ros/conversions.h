#pragma once
// ROS messages to and from the harness's values. Node time is ROS time less a fixed origin (whole seconds of the
// first stamp), so that the planner's doubles stay small and a bag replays to the same numbers.

#include <string>
#include <vector>

#include <mavros_msgs/PositionTarget.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <quadrotor_msgs/PositionCommand.h>
#include <ros/time.h>
#include <sensor_msgs/PointCloud.h>
#include <sensor_msgs/PointCloud2.h>

#include "omnitopo/harness/cloud_decoding.h"
#include "omnitopo/harness/odometry_buffer.h"
#include "omnitopo/harness/supervisor.h"
#include "omnitopo/planner/trajectory.h"

namespace omnitopo::harness::ros1 {

/// ROS time ↔ node seconds.
struct TimeBase {
  ros::Time origin;  ///< node time 0
  /// The origin at the whole seconds of `first`.
  static TimeBase at(const ros::Time& first) { return TimeBase{ros::Time(first.sec, 0)}; }
  double toNode(const ros::Time& t) const { return (t - origin).toSec(); }
  ros::Time toRos(double node_s) const { return origin + ros::Duration(node_s); }
};

/// The message's layout and bytes (not copied): decodeCloud reads it.
CloudView viewOf(const sensor_msgs::PointCloud2& msg);
/// The points of the older sensor_msgs/PointCloud (D2SLAM's), non-finite ones counted and left out.
DecodedCloud decodeCloud1(const sensor_msgs::PointCloud& msg);
/// An odometry message as a sample: pose of child_frame_id in frame_id, twist turned from the child (body) frame
/// into the world frame. Values are taken as they are: OdometryBuffer::add judges them.
OdometrySample sampleOf(const nav_msgs::Odometry& msg, const TimeBase& time);

/// quadrotor_msgs/PositionCommand for px4ctrl or a trajectory server (trajectory_flag READY, yaw as planned).
quadrotor_msgs::PositionCommand positionCommandOf(const Setpoint& sp, const TimeBase& time, const std::string& frame);
/// mavros_msgs/PositionTarget for MAVROS's setpoint_raw/local: position, velocity and acceleration in the local
/// ENU frame (MAVROS turns it into NED), yaw rate ignored.
mavros_msgs::PositionTarget positionTargetOf(const Setpoint& sp, const TimeBase& time);
/// The trajectory sampled every step_s from `from_s` (planner time) to its end, stamped in node time.
nav_msgs::Path pathOf(const planner::Trajectory& traj, double from_s, double planner_to_node_s, double step_s,
                      const TimeBase& time, const std::string& frame);

/// A PointCloud2 of float32 x, y, z (point_step 12, dense, little-endian) in `frame`.
sensor_msgs::PointCloud2 cloudOf(const std::vector<Point3f>& points, const ros::Time& stamp, const std::string& frame);
/// An odometry message: the pose of the body in the world and its velocity (twist in the body frame).
nav_msgs::Odometry odometryOf(const OdometrySample& s, const TimeBase& time, const std::string& world_frame,
                              const std::string& body_frame);

}  // namespace omnitopo::harness::ros1
