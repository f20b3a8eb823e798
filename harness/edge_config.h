#pragma once
// What the edge to a vehicle is configured by: topics, frames, the sensor's extrinsic, the setpoint rate, pairing
// and the watchdogs. The ROS node fills it from its parameters (app/ros/node_params.cpp); replay from a bag
// uses the same struct, so a bag pairs as the node would have paired it.

#include <string>

#include <Eigen/Geometry>

#include "omnitopo/core/result.h"
#include "omnitopo/harness/odometry_buffer.h"
#include "omnitopo/harness/supervisor.h"

namespace omnitopo::harness {

/// The edge's configuration; validate() before use.
struct EdgeConfig {
  std::string odom_topic = "odom";         ///< nav_msgs/Odometry: pose of the body (child frame) in world_frame
  std::string cloud_topic = "cloud";       ///< the clouds
  std::string cloud_type = "PointCloud2";  ///< or "PointCloud" (the older type, D2SLAM's)
  std::string world_frame = "world";       ///< frame of the odometry, the setpoints and the markers
  std::string cloud_frame = "body";        ///< a cloud in another frame is a fault
  Eigen::Isometry3d T_B_S = Eigen::Isometry3d::Identity();  ///< the cloud's (sensor's) frame in the body frame
  double setpoint_rate_hz = 50.0;                           ///< in [50, 100]
  double future_limit_s = 0.5;  ///< a cloud stamped this far after the newest odometry is refused (clocks differ)
  PairingConfig pairing;
  WatchdogConfig watchdog;
  bool autostart = false;  ///< start exploring at the first odometry (else: the ~start service)
  /// Names the bad field.
  Status validate() const;
};

}  // namespace omnitopo::harness
