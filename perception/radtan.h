#pragma once
// Radial-tangential (Brown-Conrady, "radtan" in Kalibr) distortion of normalised image coordinates.

#include <optional>

#include <Eigen/Core>

namespace omnitopo::perception {

/// Two radial (k1, k2) and two tangential (p1, p2) coefficients; all zero is no distortion.
struct RadTan {
  ///@{
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0;  ///< Kalibr's distortion_coeffs order, dimensionless
  ///@}
  /// All four coefficients are finite (the models refuse others).
  bool finite() const;
  /// The distorted point of m; J (when not null) is d(distorted) / dm.
  Eigen::Vector2d distort(const Eigen::Vector2d& m, Eigen::Matrix2d* J = nullptr) const;
  /// The m with distort(m) = md, by Newton from md; nullopt when it does not converge to 1e-12.
  std::optional<Eigen::Vector2d> undistort(const Eigen::Vector2d& md) const;
};

}  // namespace omnitopo::perception
