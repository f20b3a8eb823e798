#pragma once
// Double sphere model (Usenko, Demmel and Cremers 2018; Kalibr's "ds"): a direction is projected through two
// unit spheres xi apart and then by a pinhole whose centre is shifted by alpha / (1 - alpha).

#include <optional>

#include "omnitopo/core/result.h"
#include "omnitopo/perception/camera_model.h"

namespace omnitopo::perception {

/// Double sphere parameters in Kalibr's order (xi, alpha, fu, fv, pu, pv).
struct DoubleSphereParams {
  ///@{
  /// xi in (-1, 10): offset between the sphere centres; alpha in [0, 1): pinhole shift alpha / (1 - alpha).
  double xi = 0.0, alpha = 0.5;
  ///@}
  ///@{
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  ///< focal lengths, principal point (Kalibr's fu, fv, pu, pv), pixels
  ///@}
  ImageSize size;                     ///< calibrated image size
  std::optional<double> max_fov_deg;  ///< optional cap on the full field of view, degrees
};

/// The double sphere camera model; made only by make(), which checks the parameters.
class DoubleSphereModel final : public CameraModel {
 public:
  /// Checks the parameters; the field of view is the model's valid projection domain (CAM-4).
  static Result<CameraModelPtr> make(const DoubleSphereParams& params);
  std::string_view kind() const override { return "double_sphere"; }
  ImageSize imageSize() const override { return p_.size; }
  double maxAngle() const override { return max_angle_; }
  /// The parameters it was made from.
  const DoubleSphereParams& params() const noexcept { return p_; }

 protected:
  bool projectImpl(const Vec3& p_C, Vec2& uv, ProjectionJacobian* J) const override;
  bool unprojectImpl(const Vec2& uv, Vec3& ray_C) const override;

 private:
  explicit DoubleSphereModel(const DoubleSphereParams& p) : p_(p) {}
  DoubleSphereParams p_;
  double max_angle_ = 0.0;
};

}  // namespace omnitopo::perception
