#pragma once
// A camera rig: each camera's model and its pose in the body frame.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "omnitopo/core/result.h"
#include "omnitopo/perception/camera_model.h"

namespace omnitopo::perception {

/// One camera of a rig.
struct Camera {
  std::string name;                                         ///< as the calibration names it ("cam0", "1")
  CameraModelPtr model;                                     ///< never null in a checked rig
  Eigen::Isometry3d T_B_C = Eigen::Isometry3d::Identity();  ///< camera pose in the body frame (metres)
};

/// The cameras of a rig, posed in one body frame (the calibration's reference: an IMU, the first camera, or
/// a rig frame turned z up).
struct Rig {
  std::vector<Camera> cameras;  ///< a camera's index here is its id in pairs and DepthFrame::camera_id
  std::string body_frame;       ///< what the body frame is, for people ("imu", "cam0", ...)
};

/// A rig is usable: at least one camera, every model set, every pose finite and rigid (rotation orthonormal
/// with determinant 1 within 1e-6), distinct names. The error names the camera (CALIB-1).
Status checkRig(const Rig& rig);

}  // namespace omnitopo::perception
