#include "omnitopo/perception/radtan.h"

#include <cmath>

#include <Eigen/LU>

namespace omnitopo::perception {

bool RadTan::finite() const { return std::isfinite(k1) && std::isfinite(k2) && std::isfinite(p1) && std::isfinite(p2); }

Eigen::Vector2d RadTan::distort(const Eigen::Vector2d& m, Eigen::Matrix2d* J) const {
  const double x = m.x(), y = m.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + k1 * r2 + k2 * r2 * r2;
  const Eigen::Vector2d out(x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
                            y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y);
  if (J) {
    const double dradial = 2.0 * (k1 + 2.0 * k2 * r2);  // d(radial)/dx = dradial * x
    (*J)(0, 0) = radial + x * x * dradial + 2.0 * p1 * y + 6.0 * p2 * x;
    (*J)(0, 1) = x * y * dradial + 2.0 * p1 * x + 2.0 * p2 * y;
    (*J)(1, 0) = x * y * dradial + 2.0 * p1 * x + 2.0 * p2 * y;
    (*J)(1, 1) = radial + y * y * dradial + 6.0 * p1 * y + 2.0 * p2 * x;
  }
  return out;
}

std::optional<Eigen::Vector2d> RadTan::undistort(const Eigen::Vector2d& md) const {
  Eigen::Vector2d m = md;
  for (int it = 0; it < 50; ++it) {
    Eigen::Matrix2d J;
    const Eigen::Vector2d err = distort(m, &J) - md;
    if (err.norm() <= 1e-14 * (1.0 + md.norm())) return m;
    const double det = J.determinant();
    if (!(std::abs(det) > 1e-12)) return std::nullopt;
    m -= J.inverse() * err;
    if (!m.allFinite()) return std::nullopt;
  }
  if ((distort(m) - md).norm() <= 1e-12 * (1.0 + md.norm())) return m;
  return std::nullopt;
}

}  // namespace omnitopo::perception
