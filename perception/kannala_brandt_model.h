#pragma once
// Kannala-Brandt model (OpenCV's fisheye module, Kalibr's "pinhole" + "equidistant"): the image radius is an
// odd polynomial of the angle from the axis, theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8).

#include "omnitopo/core/result.h"
#include "omnitopo/perception/camera_model.h"

namespace omnitopo::perception {

/// Kannala-Brandt parameters in Kalibr's order (pinhole intrinsics, then the equidistant distortion_coeffs).
struct KannalaBrandtParams {
  ///@{
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  ///< focal lengths, principal point (Kalibr's fu, fv, pu, pv), pixels
  ///@}
  ///@{
  double k1 = 0.0, k2 = 0.0, k3 = 0.0, k4 = 0.0;  ///< coefficients of the radius polynomial in theta (radians)
  ///@}
  ImageSize size;              ///< calibrated image size
  double max_fov_deg = 180.0;  ///< full field of view, degrees (up to 360)
};

/// The Kannala-Brandt (equidistant) fisheye model; made only by make(), which checks the parameters.
class KannalaBrandtModel final : public CameraModel {
 public:
  /// Checks the parameters and that the radius grows with the angle up to max_fov / 2 (CAM-4).
  static Result<CameraModelPtr> make(const KannalaBrandtParams& params);
  std::string_view kind() const override { return "kannala_brandt"; }
  ImageSize imageSize() const override { return p_.size; }
  double maxAngle() const override { return max_angle_; }
  /// The parameters it was made from.
  const KannalaBrandtParams& params() const noexcept { return p_; }

 protected:
  bool projectImpl(const Vec3& p_C, Vec2& uv, ProjectionJacobian* J) const override;
  bool unprojectImpl(const Vec2& uv, Vec3& ray_C) const override;

 private:
  explicit KannalaBrandtModel(const KannalaBrandtParams& p) : p_(p) {}
  double radius(double theta) const;
  double radiusDerivative(double theta) const;
  KannalaBrandtParams p_;
  double max_angle_ = 0.0;
};

}  // namespace omnitopo::perception
