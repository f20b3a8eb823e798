#include "omnitopo/perception/camera_model.h"

#include <cmath>

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

namespace {
/// A direction is within the field of view up to this slack (radians), so that unproject's output, which is
/// at most maxAngle() up to rounding, projects again.
constexpr double kAngleSlack = 1e-9;

bool usable(const Vec3& p) { return p.allFinite() && p.squaredNorm() > 0.0; }
}  // namespace

double angleFromAxis(const Vec3& p) { return std::atan2(p.head<2>().norm(), p.z()); }

std::optional<Vec2> CameraModel::project(const Vec3& p_C) const {
  if (!usable(p_C) || angleFromAxis(p_C) > maxAngle() + kAngleSlack) return std::nullopt;
  Vec2 uv;
  if (!projectImpl(p_C, uv, nullptr)) return std::nullopt;
  OMNITOPO_ENSURES("CAM-1", uv.allFinite());
  return uv;
}

std::optional<Vec2> CameraModel::project(const Vec3& p_C, ProjectionJacobian& J) const {
  if (!usable(p_C) || angleFromAxis(p_C) > maxAngle() + kAngleSlack) return std::nullopt;
  Vec2 uv;
  if (!projectImpl(p_C, uv, &J)) return std::nullopt;
  OMNITOPO_ENSURES("CAM-1", uv.allFinite());
  // A projection does not change along the ray, so the Jacobian maps p_C itself to zero.
  OMNITOPO_ENSURES("CAM-3", J.allFinite() && (J * p_C).norm() <= 1e-6 * (J.norm() * p_C.norm() + 1e-12));
  return uv;
}

std::optional<Vec3> CameraModel::unproject(const Vec2& uv) const {
  if (!uv.allFinite()) return std::nullopt;
  Vec3 ray;
  if (!unprojectImpl(uv, ray) || !usable(ray)) return std::nullopt;
  ray.normalize();
  if (angleFromAxis(ray) > maxAngle()) return std::nullopt;
#ifdef OMNITOPO_CHECKED
  {
    const std::optional<Vec2> back = project(ray);
    OMNITOPO_ENSURES("CAM-2", back.has_value() && (*back - uv).norm() <= 1e-4 * (1.0 + uv.norm() * 1e-3));
  }
#endif
  return ray;
}

bool CameraModel::inImage(const Vec2& uv) const {
  const ImageSize s = imageSize();
  return uv.x() >= -0.5 && uv.y() >= -0.5 && uv.x() <= s.width - 0.5 && uv.y() <= s.height - 0.5;
}

}  // namespace omnitopo::perception
