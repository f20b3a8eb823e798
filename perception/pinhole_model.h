#pragma once
// Pinhole model with optional radial-tangential distortion: the virtual views of a stereo pair, and Kalibr's
// "pinhole" + "radtan" cameras.

#include "omnitopo/core/result.h"
#include "omnitopo/perception/camera_model.h"
#include "omnitopo/perception/radtan.h"

namespace omnitopo::perception {

/// Pinhole parameters (Kalibr's pinhole intrinsics) and radial-tangential distortion (zero: none).
struct PinholeParams {
  ///@{
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  ///< focal lengths, principal point (Kalibr's fu, fv, pu, pv), pixels
  ///@}
  RadTan distortion;  ///< applied on the plane z = 1, before the focal lengths
  ImageSize size;     ///< calibrated image size
};

/// The pinhole model; made only by make(), which checks the parameters.
class PinholeModel final : public CameraModel {
 public:
  /// Checks the parameters; the field of view is where the distortion is one to one, below 90 degrees from
  /// the axis (CAM-4).
  static Result<CameraModelPtr> make(const PinholeParams& params);
  std::string_view kind() const override { return "pinhole"; }
  ImageSize imageSize() const override { return p_.size; }
  double maxAngle() const override { return max_angle_; }
  /// The parameters it was made from.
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
