#pragma once
// Camera models: the map between directions in a camera's frame (x right, y down, z forward, OpenCV's
// convention) and its pixels (u right, v down, (0, 0) the centre of the top-left pixel). Fisheye models are
// valid beyond 180 degrees: a model projects every direction within maxAngle() of the optical axis, which
// may exceed pi/2. Pure: no IO (spec/perception.md CAM-*).

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "omnitopo/core/frame.h"

namespace omnitopo::perception {

/// A pixel position (u, v) in pixels.
using Vec2 = Eigen::Vector2d;
/// The Jacobian d(u, v) / d(x, y, z) of a projection, pixels per metre.
using ProjectionJacobian = Eigen::Matrix<double, 2, 3>;

/// Image size in pixels.
struct ImageSize {
  int width = 0;   ///< columns, pixels
  int height = 0;  ///< rows, pixels
  /// Same width and height.
  friend bool operator==(const ImageSize&, const ImageSize&) = default;
};

/// The interface every camera model implements; the public functions check the domain and the contracts,
/// the models implement the protected ones.
class CameraModel {
 public:
  virtual ~CameraModel() = default;
  /// "ocam", "mei", "kannala_brandt", "double_sphere" or "pinhole".
  virtual std::string_view kind() const = 0;
  /// The calibrated image size, pixels.
  virtual ImageSize imageSize() const = 0;
  /// The largest angle from the optical axis (+z) the model projects and unprojects, radians; more than
  /// pi/2 for a fisheye beyond 180 degrees. Within it the model is one to one (CAM-1).
  virtual double maxAngle() const = 0;

  /// The pixel of direction p_C (any positive scale); nullopt when p_C is zero, not finite, or more than
  /// maxAngle() from the optical axis (CAM-1). The pixel may lie outside the image.
  std::optional<Vec2> project(const Vec3& p_C) const;
  /// project() and its Jacobian with respect to p_C (CAM-3).
  std::optional<Vec2> project(const Vec3& p_C, ProjectionJacobian& J) const;
  /// The unit direction of pixel uv; nullopt when uv is not finite or no direction within maxAngle() maps to
  /// it (CAM-2). uv need not lie inside the image.
  std::optional<Vec3> unproject(const Vec2& uv) const;
  /// uv lies on the image: within half a pixel of the outermost pixel centres.
  bool inImage(const Vec2& uv) const;

 protected:
  /// The model's projection of a direction within maxAngle(); J is filled when not null. False when the
  /// model cannot project it (a numerical failure).
  virtual bool projectImpl(const Vec3& p_C, Vec2& uv, ProjectionJacobian* J) const = 0;
  /// The model's unprojection; ray need not be unit. False when uv maps to no direction.
  virtual bool unprojectImpl(const Vec2& uv, Vec3& ray_C) const = 0;
};

/// A shared, immutable camera model.
using CameraModelPtr = std::shared_ptr<const CameraModel>;

/// Angle of direction p from the optical axis +z, radians in [0, pi].
double angleFromAxis(const Vec3& p);

/// The largest angle in (0, limit] up to which the image radius of a direction grows strictly with its
/// angle along both image axes, sampled every step radians: the part of a model's field of view where it is
/// one to one. `radius(theta, axis)` returns the pixel distance from the image of the optical axis, or a
/// negative number where the model has no image.
template <class RadiusFn>
double monotoneAngleLimit(double limit, double step, RadiusFn&& radius) {
  double last_ok = 0.0;
  double prev[2] = {0.0, 0.0};
  for (double theta = step; theta <= limit + 1e-12; theta += step) {
    for (int axis = 0; axis < 2; ++axis) {
      const double r = radius(theta, axis);
      if (!(r > prev[axis])) return last_ok;
      prev[axis] = r;
    }
    last_ok = theta;
  }
  return last_ok;
}

}  // namespace omnitopo::perception
