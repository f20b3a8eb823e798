#pragma once
// Value types shared by every layer: positions, poses and the sensor frame.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace omnitopo {

/// A position or displacement in metres (frame given by the variable's suffix: _W world, _C virtual, _B body).
using Vec3 = Eigen::Vector3d;
/// A sensor point in metres, single precision as depth sensors deliver it.
using Point3f = Eigen::Vector3f;

/// One omnidirectional depth frame: when, where the body was, and what it saw (body frame).
struct Frame {
  double stamp_s = 0.0;                                     ///< time of the frame, seconds
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();  ///< pose of the body in the world
  std::vector<Point3f> points_B;                            ///< points in the body frame, metres
};

}  // namespace omnitopo
