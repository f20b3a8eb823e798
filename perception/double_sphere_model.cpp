#include "omnitopo/perception/double_sphere_model.h"

#include <cmath>
#include <numbers>

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

namespace {
constexpr double kPi = std::numbers::pi;
}

Result<CameraModelPtr> DoubleSphereModel::make(const DoubleSphereParams& params) {
  if (!(params.xi > -1.0 && params.xi < 10.0)) return Error{"xi must be in (-1, 10)", "intrinsics"};
  if (!(params.alpha >= 0.0 && params.alpha < 1.0)) return Error{"alpha must be in [0, 1)", "intrinsics"};
  if (!(params.fx > 0.0) || !(params.fy > 0.0) || !std::isfinite(params.fx) || !std::isfinite(params.fy))
    return Error{"focal lengths must be positive", "intrinsics"};
  if (!std::isfinite(params.cx) || !std::isfinite(params.cy))
    return Error{"principal point must be finite", "intrinsics"};
  if (params.size.width <= 0 || params.size.height <= 0 || params.size.width > 1 << 15 || params.size.height > 1 << 15)
    return Error{"must be positive (at most 32768)", "resolution"};
  if (params.max_fov_deg && !(*params.max_fov_deg > 0.0 && *params.max_fov_deg <= 360.0))
    return Error{"must be in (0, 360]", "fov"};
  std::shared_ptr<DoubleSphereModel> m(new DoubleSphereModel(params));
  // Projection is valid where z > -w2 |p| (the paper's condition); keep a margin of 1 degree inside it.
  const double a = params.alpha;
  const double w1 = a <= 0.5 ? a / (1.0 - a) : (1.0 - a) / a;
  const double w2 = (w1 + params.xi) / std::sqrt(2.0 * w1 * params.xi + params.xi * params.xi + 1.0);
  double limit = std::acos(std::clamp(-w2, -1.0, 1.0)) - kPi / 180.0;
  if (params.max_fov_deg) limit = std::min(limit, *params.max_fov_deg * kPi / 360.0);
  if (!(limit > kPi / 18.0)) return Error{"the model projects less than 10 degrees around the axis", "intrinsics"};
  const double step = kPi / 3600.0;
  const double found = monotoneAngleLimit(limit, step, [&](double theta, int axis) {
    const Vec3 p = axis == 0 ? Vec3(std::sin(theta), 0, std::cos(theta)) : Vec3(0, std::sin(theta), std::cos(theta));
    Vec2 uv;
    if (!m->projectImpl(p, uv, nullptr)) return -1.0;
    return (uv - Vec2(params.cx, params.cy)).norm();
  });
  m->max_angle_ = found >= limit - step ? limit : found - step;
  OMNITOPO_ENSURES("CAM-4", m->max_angle_ > 0.0 && m->max_angle_ <= std::numbers::pi);
  return CameraModelPtr(std::move(m));
}

bool DoubleSphereModel::projectImpl(const Vec3& P, Vec2& uv, ProjectionJacobian* J) const {
  const double x = P.x(), y = P.y(), z = P.z();
  const double xi = p_.xi, a = p_.alpha;
  const double d1 = P.norm();
  const double s = xi * d1 + z;
  const double d2 = std::sqrt(x * x + y * y + s * s);
  const double denom = a * d2 + (1.0 - a) * s;
  if (!(denom > 0.0)) return false;
  uv = Vec2(p_.fx * x / denom + p_.cx, p_.fy * y / denom + p_.cy);
  if (J) {
    const Eigen::RowVector3d ds = xi * P.transpose() / d1 + Eigen::RowVector3d(0, 0, 1);
    const Eigen::RowVector3d dd2 = (Eigen::RowVector3d(x, y, 0.0) + s * ds) / d2;
    const Eigen::RowVector3d dden = a * dd2 + (1.0 - a) * ds;
    J->row(0) = p_.fx * (Eigen::RowVector3d(1.0 / denom, 0, 0) - (x / (denom * denom)) * dden);
    J->row(1) = p_.fy * (Eigen::RowVector3d(0, 1.0 / denom, 0) - (y / (denom * denom)) * dden);
  }
  return true;
}

bool DoubleSphereModel::unprojectImpl(const Vec2& uv, Vec3& ray_C) const {
  const double mx = (uv.x() - p_.cx) / p_.fx, my = (uv.y() - p_.cy) / p_.fy;
  const double r2 = mx * mx + my * my;
  const double a = p_.alpha, xi = p_.xi;
  const double k = 1.0 - (2.0 * a - 1.0) * r2;
  if (k < 0.0) return false;
  const double mz = (1.0 - a * a * r2) / (a * std::sqrt(k) + 1.0 - a);
  const double disc = mz * mz + (1.0 - xi * xi) * r2;
  if (disc < 0.0) return false;
  const double factor = (mz * xi + std::sqrt(disc)) / (mz * mz + r2);
  ray_C = Vec3(factor * mx, factor * my, factor * mz - xi);
  return true;
}

}  // namespace omnitopo::perception
