#pragma once
// Pinhole model with optional radial-tangential distortion: the virtual views of a stereo pair, and Kalibr's
// "pinhole" + "radtan" cameras.

#include "omnitopo/core/result.h"
#include "omnitopo/perception/camera_model.h"
#include "omnitopo/perception/radtan.h"

namespace omnitopo::perception {

struct PinholeParams {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  RadTan distortion;
  ImageSize size;
};

class PinholeModel final : public CameraModel {
 public:
  /// Checks the parameters; the field of view is where the distortion is one to one, below 90 degrees from
  /// the axis (CAM-4).
  static Result<CameraModelPtr> make(const PinholeParams& params);
  std::string_view kind() const override { return "pinhole"; }
  ImageSize imageSize() const override { return p_.size; }
  double maxAngle() const override { return max_angle_; }
  const PinholeParams& params() const noexcept { return p_; }

 protected:
  bool projectImpl(const Vec3& p_C, Vec2& uv, ProjectionJacobian* J) const override;
  bool unprojectImpl(const Vec2& uv, Vec3& ray_C) const override;

 private:
  explicit PinholeModel(const PinholeParams& p) : p_(p) {}
  PinholeParams p_;
  double max_angle_ = 0.0;
};

}  // namespace omnitopo::perception
