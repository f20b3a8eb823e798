#pragma once
// Scaramuzza's omnidirectional model (OCamCalib), in the layout of the ITBT / OmniMVS configuration: a
// polynomial from the image radius rho to the ray's z, an affine map of the image plane, and a field of view.
// The inverse polynomial (angle -> rho) is only the starting point of project(), which then solves the forward
// polynomial by Newton, so project and unproject are exact inverses (CAM-2).

#include <vector>

#include "omnitopo/core/result.h"
#include "omnitopo/perception/camera_model.h"

namespace omnitopo::perception {

/// OCam parameters as the calibration states them.
struct OCamParams {
  std::vector<double> poly;      ///< a0, a1, ...: the ray of radius rho is (rho, -(a0 + a1 rho + ...)), a0 < 0
  std::vector<double> inv_poly;  ///< b0, b1, ...: rho of the elevation angle (angle from the axis - pi/2)
  double center_row = 0.0;       ///< image of the optical axis, row (pixels)
  double center_col = 0.0;       ///< image of the optical axis, column (pixels)
  ///@{
  double c = 1.0, d = 0.0, e = 0.0;  ///< affine [row; col] = [c d; e 1] [x; y] + centre
  ///@}
  ImageSize size;              ///< calibrated image size
  double max_fov_deg = 180.0;  ///< full field of view, degrees (up to 360)
};

/// Scaramuzza's omnidirectional model; made only by make(), which checks the parameters.
class OCamModel final : public CameraModel {
 public:
  /// Checks the parameters (the error's `where` names the field): a0 < 0, the polynomials finite, the affine
  /// map invertible, the size positive, and the angle growing with rho up to max_fov / 2 (CAM-4).
  static Result<CameraModelPtr> make(const OCamParams& params);
  std::string_view kind() const override { return "ocam"; }
  ImageSize imageSize() const override { return p_.size; }
  double maxAngle() const override { return max_angle_; }
  /// The parameters it was made from.
  const OCamParams& params() const noexcept { return p_; }
  /// The largest rho (pixels, before the affine map) unproject accepts: the image radius of maxAngle().
  double maxRho() const noexcept { return max_rho_; }

 protected:
  bool projectImpl(const Vec3& p_C, Vec2& uv, ProjectionJacobian* J) const override;
  bool unprojectImpl(const Vec2& uv, Vec3& ray_C) const override;

 private:
  explicit OCamModel(const OCamParams& p) : p_(p) {}
  double poly(double rho) const;
  double polyDerivative(double rho) const;
  /// Angle from the axis of the ray of radius rho.
  double angleOfRho(double rho) const { return std::atan2(rho, -poly(rho)); }
  /// rho of the ray at angle phi from the axis, by Newton from the inverse polynomial.
  bool rhoOfAngle(double phi, double& rho) const;

  OCamParams p_;
  double max_angle_ = 0.0;
  double max_rho_ = 0.0;
};

}  // namespace omnitopo::perception
