#pragma once
// Mei's unified omnidirectional model ("omni" in Kalibr) with radial-tangential distortion: a direction is
// put on the unit sphere, projected from a centre xi behind the sphere's centre onto the plane z = 1,
// distorted, and scaled by the focal lengths.

#include <optional>

#include "omnitopo/core/result.h"
#include "omnitopo/perception/camera_model.h"
#include "omnitopo/perception/radtan.h"

namespace omnitopo::perception {

/// Unified-model parameters in Kalibr's order (xi, fu, fv, pu, pv) plus radtan coefficients.
struct MeiParams {
  double xi = 1.0;  ///< distance of the projection centre behind the sphere's centre, sphere radii, [0, 100]
  ///@{
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  ///< focal lengths, principal point (Kalibr's fu, fv, pu, pv), pixels
  ///@}
  RadTan distortion;  ///< applied on the plane z = 1, before the focal lengths
  ImageSize size;     ///< calibrated image size
  /// Optional cap on the full field of view, degrees; without it the field of view is where the model is one
  /// to one (for xi > 1 up to acos(-1 / xi) from the axis).
  std::optional<double> max_fov_deg;
};

/// Mei's unified omnidirectional model; made only by make(), which checks the parameters.
class MeiModel final : public CameraModel {
 public:
  /// Checks the parameters (the error's `where` names the field) and finds the one-to-one field of view (CAM-4).
  static Result<CameraModelPtr> make(const MeiParams& params);
  std::string_view kind() const override { return "mei"; }
  ImageSize imageSize() const override { return p_.size; }
  double maxAngle() const override { return max_angle_; }
  /// The parameters it was made from.
  const MeiParams& params() const noexcept { return p_; }

 protected:
  bool projectImpl(const Vec3& p_C, Vec2& uv, ProjectionJacobian* J) const override;
  bool unprojectImpl(const Vec2& uv, Vec3& ray_C) const override;

 private:
  explicit MeiModel(const MeiParams& p) : p_(p) {}
  MeiParams p_;
  double max_angle_ = 0.0;
};

}  // namespace omnitopo::perception
