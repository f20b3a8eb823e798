#pragma once
// A 2D scene of axis-aligned boxes and discs, ray cast analytically: descriptors for graph tests without the
// simulator.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "omnitopo/core/descriptor.h"

namespace omnitopo::testing {

struct Rect {
  double x0, y0, x1, y1;
};
struct Disc {
  double x, y, r;
};

struct Scene {
  std::vector<Rect> rects;
  std::vector<Disc> discs;

  bool occupied(double x, double y) const {
    for (const Rect& b : rects)
      if (x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1) return true;
    for (const Disc& d : discs)
      if (std::hypot(x - d.x, y - d.y) <= d.r) return true;
    return false;
  }

  /// Distance along (cx, cy) from (ox, oy) to the first obstacle, or nullopt within max_range.
  std::optional<double> cast(double ox, double oy, double cx, double cy, double max_range) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Rect& b : rects) {
      double t0 = 0.0, t1 = max_range;
      bool hit = true;
      for (int axis = 0; axis < 2 && hit; ++axis) {
        const double o = axis == 0 ? ox : oy, c = axis == 0 ? cx : cy;
        const double lo = axis == 0 ? b.x0 : b.y0, hi = axis == 0 ? b.x1 : b.y1;
        if (std::abs(c) < 1e-12) {
          if (o < lo || o > hi) hit = false;
        } else {
          double a = (lo - o) / c, z = (hi - o) / c;
          if (a > z) std::swap(a, z);
          t0 = std::max(t0, a);
          t1 = std::min(t1, z);
          if (t0 > t1) hit = false;
        }
      }
      if (hit) best = std::min(best, t0);
    }
    for (const Disc& d : discs) {
      const double fx = ox - d.x, fy = oy - d.y;
      const double b = fx * cx + fy * cy, c = fx * fx + fy * fy - d.r * d.r;
      const double disc = b * b - c;
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t >= 0)
        best = std::min(best, t);
      else if (c <= 0)
        best = 0.0;
    }
    if (best < max_range) return best;
    return std::nullopt;
  }

  /// A planar ring of points as the omnidirectional sensor would return them at (ox, oy), body = world axes.
  std::vector<Point3f> scan(double ox, double oy, double max_range, int rays = 1440) const {
    std::vector<Point3f> pts;
    for (int k = 0; k < rays; ++k) {
      const double a = (k + 0.5) * 2 * std::numbers::pi / rays;
      const double cx = std::cos(a), cy = std::sin(a);
      if (auto t = cast(ox, oy, cx, cy, max_range))
        pts.emplace_back(static_cast<float>(*t * cx), static_cast<float>(*t * cy), 0.0f);
    }
    return pts;
  }

  Descriptor descriptorAt(double ox, double oy, const DescriptorConfig& cfg, int rays = 1440) const {
    return makeDescriptor(scan(ox, oy, cfg.d_max, rays), Eigen::Matrix3d::Identity(), cfg).value().descriptor;
  }
};

/// A 12 x 8 m room with a 1 m door in its east wall leading to a corridor, and one pillar.
inline Scene roomWithDoor() {
  Scene s;
  s.rects = {{-0.1, -0.1, 12.1, 0.0}, {-0.1, 8.0, 12.1, 8.1}, {-0.1, -0.1, 0.0, 8.1}, {12.0, -0.1, 12.1, 3.5},
             {12.0, 4.5, 12.1, 8.1},  {12.0, 3.4, 20.0, 3.5}, {12.0, 4.5, 20.0, 4.6}};
  s.discs = {{5.0, 5.0, 0.4}};
  return s;
}

}  // namespace omnitopo::testing
