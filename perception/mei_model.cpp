#include "omnitopo/perception/mei_model.h"

#include <cmath>
#include <numbers>

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

namespace {
constexpr double kPi = std::numbers::pi;
}

Result<CameraModelPtr> MeiModel::make(const MeiParams& params) {
  if (!(params.xi >= 0.0) || !std::isfinite(params.xi) || params.xi > 100.0)
    return Error{"xi must be in [0, 100]", "intrinsics"};
  if (!(params.fx > 0.0) || !(params.fy > 0.0) || !std::isfinite(params.fx) || !std::isfinite(params.fy))
    return Error{"focal lengths must be positive", "intrinsics"};
  if (!std::isfinite(params.cx) || !std::isfinite(params.cy))
    return Error{"principal point must be finite", "intrinsics"};
  if (!params.distortion.finite()) return Error{"must be finite", "distortion_coeffs"};
  if (params.size.width <= 0 || params.size.height <= 0 || params.size.width > 1 << 15 || params.size.height > 1 << 15)
    return Error{"must be positive (at most 32768)", "resolution"};
  if (params.max_fov_deg && !(*params.max_fov_deg > 0.0 && *params.max_fov_deg <= 360.0))
    return Error{"must be in (0, 360]", "fov"};
  std::shared_ptr<MeiModel> m(new MeiModel(params));
  // Where the sphere projection folds back (xi > 1) the model stops being one to one; keep a margin of 1 degree.
  double limit = params.xi > 1.0 ? std::acos(-1.0 / params.xi) - kPi / 180.0 : kPi / 2.0 - kPi / 180.0;
  if (params.max_fov_deg) limit = std::min(limit, *params.max_fov_deg * kPi / 360.0);
  const double step = kPi / 3600.0;
  const double found = monotoneAngleLimit(limit, step, [&](double theta, int axis) {
    const Vec3 p = axis == 0 ? Vec3(std::sin(theta), 0, std::cos(theta)) : Vec3(0, std::sin(theta), std::cos(theta));
    Vec2 uv;
    if (!m->projectImpl(p, uv, nullptr)) return -1.0;
    return (uv - Vec2(params.cx, params.cy)).norm();
  });
  if (found < std::min(limit, kPi / 18.0))
    return Error{"the distortion folds the image within 10 degrees of the axis", "distortion_coeffs"};
  m->max_angle_ = params.max_fov_deg && found >= limit - step ? limit : found - step;
  OMNITOPO_ENSURES("CAM-4", m->max_angle_ > 0.0 && m->max_angle_ <= std::numbers::pi);
  return CameraModelPtr(std::move(m));
}

bool MeiModel::projectImpl(const Vec3& P, Vec2& uv, ProjectionJacobian* J) const {
  const double d = P.norm();
  const double denom = P.z() + p_.xi * d;
  if (!(denom > 0.0)) return false;
  const Vec2 m(P.x() / denom, P.y() / denom);
  Eigen::Matrix2d Jd;
  const Vec2 md = p_.distortion.distort(m, J ? &Jd : nullptr);
  uv = Vec2(p_.fx * md.x() + p_.cx, p_.fy * md.y() + p_.cy);
  if (J) {
    const Eigen::RowVector3d ddenom(p_.xi * P.x() / d, p_.xi * P.y() / d, 1.0 + p_.xi * P.z() / d);
    Eigen::Matrix<double, 2, 3> dm;
    dm.row(0) = Eigen::RowVector3d(1.0 / denom, 0.0, 0.0) - (P.x() / (denom * denom)) * ddenom;
    dm.row(1) = Eigen::RowVector3d(0.0, 1.0 / denom, 0.0) - (P.y() / (denom * denom)) * ddenom;
    const Eigen::Matrix2d K = Eigen::Vector2d(p_.fx, p_.fy).asDiagonal();
    *J = K * Jd * dm;
  }
  return true;
}

bool MeiModel::unprojectImpl(const Vec2& uv, Vec3& ray_C) const {
  const std::optional<Vec2> m = p_.distortion.undistort(Vec2((uv.x() - p_.cx) / p_.fx, (uv.y() - p_.cy) / p_.fy));
  if (!m) return false;
  const double r2 = m->squaredNorm();
  const double disc = 1.0 + (1.0 - p_.xi * p_.xi) * r2;
  if (disc < 0.0) return false;
  const double factor = (p_.xi + std::sqrt(disc)) / (1.0 + r2);
  ray_C = Vec3(factor * m->x(), factor * m->y(), factor - p_.xi);
  return true;
}

}  // namespace omnitopo::perception
