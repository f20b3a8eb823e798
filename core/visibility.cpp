#include "omnitopo/core/visibility.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "omnitopo/core/sector_math.h"

namespace omnitopo {

Status VisibilityConfig::validate() const {
  if (!std::isfinite(window_deg) || window_deg <= 0.0 || window_deg >= 360.0)
    return Error{"must be in (0, 360) degrees, got " + std::to_string(window_deg), "visibility.window_deg"};
  if (!std::isfinite(corridor_half_width) || corridor_half_width < 0.0 || corridor_half_width > 10.0)
    return Error{"must be in [0, 10] metres, got " + std::to_string(corridor_half_width),
                 "visibility.corridor_half_width"};
  if (!std::isfinite(target_check_half_width) || target_check_half_width < 0.0 || target_check_half_width > 10.0)
    return Error{"must be in [0, 10] metres, got " + std::to_string(target_check_half_width),
                 "visibility.target_check_half_width"};
  return Ok{};
}

SectorGeometry::SectorGeometry(int n) : n_(n), width_(2.0 * std::numbers::pi / n) {
  OMNITOPO_EXPECTS("VIS-2", n >= 1);
  cos_.resize(static_cast<std::size_t>(n) + 1);
  sin_.resize(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    const double a = (k == n ? 0 : k) * width_;
    cos_[static_cast<std::size_t>(k)] = std::cos(a);
    sin_[static_cast<std::size_t>(k)] = std::sin(a);
  }
}

namespace {
// cos and |sin| of the angle between border k and the unit vector (ux, uy).
struct Offset {
  double c, s;
};
Offset borderOffset(const SectorGeometry& g, int k, double ux, double uy) {
  const double cb = g.cosBorder(k), sb = g.sinBorder(k);
  return {cb * ux + sb * uy, std::abs(cb * uy - sb * ux)};
}
// The border of sector j angularly nearest to direction (ux, uy).
Offset nearestBorder(const SectorGeometry& g, int j, double ux, double uy) {
  const Offset a = borderOffset(g, j, ux, uy), b = borderOffset(g, j + 1, ux, uy);
  return a.c >= b.c ? a : b;
}
}  // namespace

double distanceToSectorArc(const SectorGeometry& g, int j, double d, double px, double py) {
  OMNITOPO_EXPECTS("VIS-2", j >= 0 && j < g.size() && d >= 0.0);
  const double rho = std::hypot(px, py);
  if (rho == 0.0) return d;
  if (sector_math::exactSector(px, py, g.size()) == j) return std::abs(rho - d);
  const Offset o = nearestBorder(g, j, px / rho, py / rho);
  return std::sqrt(std::max(0.0, rho * rho + d * d - 2.0 * rho * d * o.c));
}

namespace {
// What arcToSegmentDistance needs of the segment (0, 0)-(tx, ty), computed once per segment, not once per sector.
struct SegmentGeometry {
  double r;       // length
  int sector;     // sector of (tx, ty); meaningful when r > 0
  double ux, uy;  // unit direction; meaningful when r > 0
  SegmentGeometry(const SectorGeometry& g, double tx, double ty) : r(std::hypot(tx, ty)), sector(0), ux(0), uy(0) {
    if (r == 0.0) return;
    sector = sector_math::exactSector(tx, ty, g.size());
    ux = tx / r;
    uy = ty / r;
  }
};

double arcToSegmentDistance(const SectorGeometry& g, int j, double d, const SegmentGeometry& t) {
  if (t.r == 0.0) return d;
  if (t.sector == j) return d <= t.r ? 0.0 : d - t.r;
  const Offset o = nearestBorder(g, j, t.ux, t.uy);
  const double proj = d * o.c;
  if (proj <= 0.0) return d;
  if (proj < t.r) return d * o.s;
  return std::sqrt(std::max(0.0, d * d + t.r * t.r - 2.0 * d * t.r * o.c));
}
}  // namespace

double arcToSegmentDistance(const SectorGeometry& g, int j, double d, double tx, double ty) {
  OMNITOPO_EXPECTS("VIS-2", j >= 0 && j < g.size() && d >= 0.0);
  return arcToSegmentDistance(g, j, d, SegmentGeometry(g, tx, ty));
}

namespace {
Sight windowRule(const Descriptor& D, double dx, double dy, double r, const VisibilityConfig& cfg) {
  const int n = D.size();
  const double w = D.sectorWidthRad();
  double a = std::atan2(dy, dx);
  if (a < 0.0) a += 2.0 * std::numbers::pi;
  const double half = 0.5 * cfg.window_deg * std::numbers::pi / 180.0;
  const auto lo = static_cast<long>(std::floor((a - half) / w));
  const auto hi = static_cast<long>(std::floor((a + half) / w));
  for (long k = lo; k <= hi; ++k) {
    const int j = static_cast<int>(((k % n) + n) % n);
    if (!(D[j] > r)) return D.isEmptySector(j) ? Sight::BlockedByUnknown : Sight::BlockedByObstacle;
  }
  return Sight::Clear;
}

Sight corridorRule(const Descriptor& D, const SectorGeometry& g, double dx, double dy, const VisibilityConfig& cfg) {
  bool unknown = false;
  const SegmentGeometry t(g, dx, dy);
  const std::vector<float>& ranges = D.ranges();
  const double w = cfg.corridor_half_width;
  for (int j = 0; j < D.size(); ++j) {
    const float d = ranges[static_cast<std::size_t>(j)];
    // The segment lies within t.r of the origin, so an arc farther than t.r + w is farther than w from all of
    // it; the margin keeps this skip exact under the rounding of arcToSegmentDistance.
    if (d - t.r > w + 1e-6 * (1.0 + d)) continue;
    if (arcToSegmentDistance(g, j, d, t) <= w) {
      if (!(d >= D.dMax())) return Sight::BlockedByObstacle;
      unknown = true;
    }
  }
  return unknown ? Sight::BlockedByUnknown : Sight::Clear;
}
}  // namespace

Sight sightLine(const Descriptor& D, const SectorGeometry& g, const Eigen::Vector3d& origin_W,
                const Eigen::Vector3d& target_W, double height, const VisibilityConfig& cfg) {
  OMNITOPO_EXPECTS("VIS-1", !D.empty() && g.size() == D.size() && origin_W.allFinite() && target_W.allFinite());
  const double dx = target_W.x() - origin_W.x(), dy = target_W.y() - origin_W.y();
  const double r = std::hypot(dx, dy);
  if (!(std::abs(target_W.z() - origin_W.z()) < 0.5 * height) || !(r < D.dMax())) return Sight::OutOfRange;
  if (r == 0.0) return Sight::Clear;
  OMNITOPO_EXPECTS("VIS-5", cfg.corridor_half_width >= 0.0 && cfg.window_deg > 0.0 && cfg.window_deg < 360.0);
  const Sight s = cfg.rule == SightRule::Window ? windowRule(D, dx, dy, r, cfg) : corridorRule(D, g, dx, dy, cfg);
  OMNITOPO_ENSURES("VIS-3", s != Sight::Clear || D[sector_math::exactSector(dx, dy, D.size())] > r);
  return s;
}

}  // namespace omnitopo
