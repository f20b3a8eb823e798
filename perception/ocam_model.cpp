#include "omnitopo/perception/ocam_model.h"

#include <cmath>
#include <numbers>

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

namespace {
double horner(const std::vector<double>& c, double x) {
  double v = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * x + *it;
  return v;
}
bool allFinite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}
}  // namespace

double OCamModel::poly(double rho) const { return horner(p_.poly, rho); }

double OCamModel::polyDerivative(double rho) const {
  double v = 0.0;
  for (std::size_t i = p_.poly.size(); i-- > 1;) v = v * rho + static_cast<double>(i) * p_.poly[i];
  return v;
}

Result<CameraModelPtr> OCamModel::make(const OCamParams& params) {
  if (params.poly.size() < 2 || params.poly.size() > 32 || !allFinite(params.poly))
    return Error{"must hold 2 to 32 finite coefficients", "poly"};
  if (!(params.poly[0] < 0.0)) return Error{"the constant term must be negative (the optical axis is +z)", "poly"};
  if (params.inv_poly.empty() || params.inv_poly.size() > 64 || !allFinite(params.inv_poly))
    return Error{"must hold 1 to 64 finite coefficients", "inv_poly"};
  if (!std::isfinite(params.center_row) || !std::isfinite(params.center_col)) return Error{"must be finite", "center"};
  const double det = params.c - params.d * params.e;
  if (!std::isfinite(params.c) || !std::isfinite(params.d) || !std::isfinite(params.e) || !(std::abs(det) > 1e-6))
    return Error{"must be finite with c - d e != 0", "affine"};
  if (params.size.width <= 0 || params.size.height <= 0 || params.size.width > 1 << 15 || params.size.height > 1 << 15)
    return Error{"must be positive (at most 32768)", "image_size"};
  if (!(params.max_fov_deg > 0.0 && params.max_fov_deg <= 360.0)) return Error{"must be in (0, 360]", "max_fov"};
  std::shared_ptr<OCamModel> m(new OCamModel(params));
  // Walk rho outwards until the ray's angle reaches max_fov / 2; it must grow all the way (one to one).
  const double want = params.max_fov_deg * std::numbers::pi / 360.0;
  const double rho_limit = 4.0 * std::hypot(params.size.width, params.size.height);
  const double step = rho_limit / 20000.0;
  double prev = 0.0;
  double rho = 0.0;
  while (prev < want) {
    rho += step;
    const double a = m->angleOfRho(rho);
    if (!(a > prev) || rho > rho_limit)
      return Error{"the ray's angle stops growing with the image radius at " +
                       std::to_string(prev * 360.0 / std::numbers::pi) + " degrees of field of view, before max_fov",
                   "poly"};
    prev = a;
  }
  m->max_angle_ = want;
  if (!m->rhoOfAngle(want, m->max_rho_)) return Error{"cannot invert the polynomial at max_fov / 2", "poly"};
  OMNITOPO_ENSURES("CAM-4", m->max_angle_ > 0.0 && m->max_angle_ <= std::numbers::pi);
  return CameraModelPtr(std::move(m));
}

bool OCamModel::rhoOfAngle(double phi, double& rho) const {
  // g(rho) = rho cos(phi) + poly(rho) sin(phi) is zero where the ray of radius rho has angle phi.
  rho = horner(p_.inv_poly, phi - std::numbers::pi / 2.0);
  if (!std::isfinite(rho) || rho < 0.0) rho = 0.0;
  const double c = std::cos(phi), s = std::sin(phi);
  for (int it = 0; it < 30; ++it) {
    const double g = rho * c + poly(rho) * s;
    const double dg = c + polyDerivative(rho) * s;
    if (!(std::abs(dg) > 1e-300)) return false;
    const double step = g / dg;
    rho -= step;
    if (!std::isfinite(rho)) return false;
    if (std::abs(step) <= 1e-12 * (1.0 + std::abs(rho))) return rho >= -1e-9;
  }
  return false;
}

bool OCamModel::projectImpl(const Vec3& P, Vec2& uv, ProjectionJacobian* J) const {
  const double X = P.x(), Y = P.y(), Z = P.z();
  const double n = std::hypot(X, Y);
  const double phi = std::atan2(n, Z);
  double rho = 0.0;
  if (!rhoOfAngle(phi, rho)) return false;
  rho = std::max(rho, 0.0);
  // Radial unit direction in the image (x along rows, y along columns in OCam's naming).
  const double a = n > 0.0 ? X / n : 0.0;  // column direction
  const double b = n > 0.0 ? Y / n : 0.0;  // row direction
  const double xs = rho * b, ys = rho * a;
  uv = Vec2(p_.e * xs + ys + p_.center_col, p_.c * xs + p_.d * ys + p_.center_row);
  if (J) {
    const double r2 = n * n + Z * Z;
    const double c = std::cos(phi), s = std::sin(phi);
    const double drho = -(-rho * s + poly(rho) * c) / (c + polyDerivative(rho) * s);
    Eigen::Matrix<double, 2, 3> dw;  // d(xs, ys) / dP
    if (n > 1e-9 * std::sqrt(r2)) {
      const Eigen::RowVector3d dphi(X * Z / (n * r2), Y * Z / (n * r2), -n / r2);
      const double n3 = n * n * n;
      const Eigen::RowVector3d da(Y * Y / n3, -X * Y / n3, 0.0);
      const Eigen::RowVector3d db(-X * Y / n3, X * X / n3, 0.0);
      dw.row(0) = b * drho * dphi + rho * db;
      dw.row(1) = a * drho * dphi + rho * da;
    } else {
      // On the axis: xs ~ drho(0) Y / Z and ys ~ drho(0) X / Z.
      dw << 0.0, drho / Z, -drho * Y / (Z * Z), drho / Z, 0.0, -drho * X / (Z * Z);
    }
    Eigen::Matrix2d A;
    A << p_.e, 1.0, p_.c, p_.d;
    *J = A * dw;
  }
  return true;
}

bool OCamModel::unprojectImpl(const Vec2& uv, Vec3& ray_C) const {
  const double row = uv.y() - p_.center_row, col = uv.x() - p_.center_col;
  const double inv_det = 1.0 / (p_.c - p_.d * p_.e);
  const double x = inv_det * (row - p_.d * col);
  const double y = inv_det * (-p_.e * row + p_.c * col);
  const double rho = std::hypot(x, y);
  if (rho > max_rho_ * (1.0 + 1e-12)) return false;
  ray_C = Vec3(y, x, -poly(rho));
  return true;
}

}  // namespace omnitopo::perception
