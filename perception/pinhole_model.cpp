#include "omnitopo/perception/pinhole_model.h"

#include <cmath>
#include <numbers>

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

namespace {
constexpr double kPi = std::numbers::pi;
}

Result<CameraModelPtr> PinholeModel::make(const PinholeParams& params) {
  if (!(params.fx > 0.0) || !(params.fy > 0.0) || !std::isfinite(params.fx) || !std::isfinite(params.fy))
    return Error{"focal lengths must be positive", "intrinsics"};
  if (!std::isfinite(params.cx) || !std::isfinite(params.cy))
    return Error{"principal point must be finite", "intrinsics"};
  if (!params.distortion.finite()) return Error{"must be finite", "distortion_coeffs"};
  if (params.size.width <= 0 || params.size.height <= 0 || params.size.width > 1 << 15 || params.size.height > 1 << 15)
    return Error{"must be positive (at most 32768)", "resolution"};
  std::shared_ptr<PinholeModel> m(new PinholeModel(params));
  const double limit = kPi / 2.0 - kPi / 36.0;  // 85 degrees: beyond it a pinhole image is unbounded
  const double step = kPi / 3600.0;
  const double found = monotoneAngleLimit(limit, step, [&](double theta, int axis) {
    const Vec3 p = axis == 0 ? Vec3(std::sin(theta), 0, std::cos(theta)) : Vec3(0, std::sin(theta), std::cos(theta));
    Vec2 uv;
    if (!m->projectImpl(p, uv, nullptr)) return -1.0;
    return (uv - Vec2(params.cx, params.cy)).norm();
  });
  if (found < kPi / 18.0)
    return Error{"the distortion folds the image within 10 degrees of the axis", "distortion_coeffs"};
  m->max_angle_ = found >= limit - step ? limit : found - step;
  OMNITOPO_ENSURES("CAM-4", m->max_angle_ > 0.0 && m->max_angle_ <= std::numbers::pi);
  return CameraModelPtr(std::move(m));
}

bool PinholeModel::projectImpl(const Vec3& P, Vec2& uv, ProjectionJacobian* J) const {
  if (!(P.z() > 0.0)) return false;
  const Vec2 m(P.x() / P.z(), P.y() / P.z());
  Eigen::Matrix2d Jd;
  const Vec2 md = p_.distortion.distort(m, J ? &Jd : nullptr);
  uv = Vec2(p_.fx * md.x() + p_.cx, p_.fy * md.y() + p_.cy);
  if (J) {
    Eigen::Matrix<double, 2, 3> dm;
    dm << 1.0 / P.z(), 0.0, -P.x() / (P.z() * P.z()), 0.0, 1.0 / P.z(), -P.y() / (P.z() * P.z());
    *J = Eigen::Vector2d(p_.fx, p_.fy).asDiagonal() * Jd * dm;
  }
  return true;
}

bool PinholeModel::unprojectImpl(const Vec2& uv, Vec3& ray_C) const {
  const std::optional<Vec2> m = p_.distortion.undistort(Vec2((uv.x() - p_.cx) / p_.fx, (uv.y() - p_.cy) / p_.fy));
  if (!m) return false;
  ray_C = Vec3(m->x(), m->y(), 1.0);
  return true;
}

}  // namespace omnitopo::perception
