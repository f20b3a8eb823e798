#include "omnitopo/perception/kannala_brandt_model.h"

#include <cmath>
#include <numbers>

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

double KannalaBrandtModel::radius(double t) const {
  const double t2 = t * t;
  return t * (1.0 + t2 * (p_.k1 + t2 * (p_.k2 + t2 * (p_.k3 + t2 * p_.k4))));
}

double KannalaBrandtModel::radiusDerivative(double t) const {
  const double t2 = t * t;
  return 1.0 + t2 * (3.0 * p_.k1 + t2 * (5.0 * p_.k2 + t2 * (7.0 * p_.k3 + t2 * 9.0 * p_.k4)));
}

Result<CameraModelPtr> KannalaBrandtModel::make(const KannalaBrandtParams& params) {
  if (!(params.fx > 0.0) || !(params.fy > 0.0) || !std::isfinite(params.fx) || !std::isfinite(params.fy))
    return Error{"focal lengths must be positive", "intrinsics"};
  if (!std::isfinite(params.cx) || !std::isfinite(params.cy))
    return Error{"principal point must be finite", "intrinsics"};
  if (!std::isfinite(params.k1) || !std::isfinite(params.k2) || !std::isfinite(params.k3) || !std::isfinite(params.k4))
    return Error{"must be finite", "distortion_coeffs"};
  if (params.size.width <= 0 || params.size.height <= 0 || params.size.width > 1 << 15 || params.size.height > 1 << 15)
    return Error{"must be positive (at most 32768)", "resolution"};
  if (!(params.max_fov_deg > 0.0 && params.max_fov_deg <= 360.0)) return Error{"must be in (0, 360]", "fov"};
  std::shared_ptr<KannalaBrandtModel> m(new KannalaBrandtModel(params));
  const double want = params.max_fov_deg * std::numbers::pi / 360.0;
  const int steps = 3600;
  for (int i = 0; i <= steps; ++i)
    if (!(m->radiusDerivative(want * i / steps) > 0.0))
      return Error{"the image radius stops growing with the angle before max_fov / 2 (" +
                       std::to_string(want * i / steps * 180.0 / std::numbers::pi) + " degrees from the axis)",
                   "distortion_coeffs"};
  m->max_angle_ = want;
  OMNITOPO_ENSURES("CAM-4", m->max_angle_ > 0.0 && m->max_angle_ <= std::numbers::pi);
  return CameraModelPtr(std::move(m));
}

bool KannalaBrandtModel::projectImpl(const Vec3& P, Vec2& uv, ProjectionJacobian* J) const {
  const double X = P.x(), Y = P.y(), Z = P.z();
  const double n = std::hypot(X, Y);
  const double theta = std::atan2(n, Z);
  const double r = radius(theta);
  const double a = n > 0.0 ? X / n : 0.0, b = n > 0.0 ? Y / n : 0.0;
  uv = Vec2(p_.fx * r * a + p_.cx, p_.fy * r * b + p_.cy);
  if (J) {
    const double r2 = n * n + Z * Z;
    Eigen::Matrix<double, 2, 3> dw;  // d(r a, r b) / dP
    if (n > 1e-9 * std::sqrt(r2)) {
      const double dr = radiusDerivative(theta);
      const Eigen::RowVector3d dtheta(X * Z / (n * r2), Y * Z / (n * r2), -n / r2);
      const double n3 = n * n * n;
      dw.row(0) = a * dr * dtheta + r * Eigen::RowVector3d(Y * Y / n3, -X * Y / n3, 0.0);
      dw.row(1) = b * dr * dtheta + r * Eigen::RowVector3d(-X * Y / n3, X * X / n3, 0.0);
    } else {
      dw << 1.0 / Z, 0.0, -X / (Z * Z), 0.0, 1.0 / Z, -Y / (Z * Z);
    }
    J->row(0) = p_.fx * dw.row(0);
    J->row(1) = p_.fy * dw.row(1);
  }
  return true;
}

bool KannalaBrandtModel::unprojectImpl(const Vec2& uv, Vec3& ray_C) const {
  const Vec2 m((uv.x() - p_.cx) / p_.fx, (uv.y() - p_.cy) / p_.fy);
  const double rd = m.norm();
  if (rd > radius(max_angle_) * (1.0 + 1e-12)) return false;
  if (rd == 0.0) {
    ray_C = Vec3(0, 0, 1);
    return true;
  }
  // Newton on radius(theta) = rd from the equidistant guess; the radius grows strictly on [0, max_angle].
  double theta = std::min(rd, max_angle_);
  for (int it = 0; it < 50; ++it) {
    const double step = (radius(theta) - rd) / radiusDerivative(theta);
    theta = std::clamp(theta - step, 0.0, max_angle_);
    if (std::abs(step) <= 1e-14 * (1.0 + theta)) break;
  }
  if (!(std::abs(radius(theta) - rd) <= 1e-10 * (1.0 + rd))) return false;
  ray_C = Vec3(std::sin(theta) * m.x() / rd, std::sin(theta) * m.y() / rd, std::cos(theta));
  return true;
}

}  // namespace omnitopo::perception
