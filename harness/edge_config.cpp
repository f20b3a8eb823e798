#include "omnitopo/harness/edge_config.h"

#include <cmath>

namespace omnitopo::harness {

Status EdgeConfig::validate() const {
  if (odom_topic.empty()) return Error{"must name a topic", "odom_topic"};
  if (cloud_topic.empty()) return Error{"must name a topic", "cloud_topic"};
  if (cloud_type != "PointCloud2" && cloud_type != "PointCloud")
    return Error{"must be PointCloud2 or PointCloud, not '" + cloud_type + "'", "cloud_type"};
  if (world_frame.empty()) return Error{"must name a frame", "world_frame"};
  if (cloud_frame.empty()) return Error{"must name a frame", "cloud_frame"};
  if (!T_B_S.matrix().allFinite() ||
      !(T_B_S.linear().transpose() * T_B_S.linear()).isApprox(Eigen::Matrix3d::Identity(), 1e-6))
    return Error{"must be a finite rigid transform (unit quaternion)", "extrinsic"};
  if (!(setpoint_rate_hz >= 50.0 && setpoint_rate_hz <= 100.0))
    return Error{"must be in [50, 100] Hz", "setpoint_rate_hz"};
  if (!(future_limit_s >= pairing.tolerance_s && std::isfinite(future_limit_s)))
    return Error{"must be at least pairing.tolerance_s", "future_limit_s"};
  if (Status s = pairing.validate(); !s) return Error{s.error().message, "pairing." + s.error().where};
  if (Status s = watchdog.validate(); !s) return Error{s.error().message, "watchdog." + s.error().where};
  return Ok{};
}

}  // namespace omnitopo::harness
