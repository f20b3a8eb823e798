#pragma once
// 3D DDA (Amanatides-Woo) over a uniform grid: the cells a segment passes through, in order.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <Eigen/Core>

#include "omnitopo/core/frame.h"

namespace omnitopo::dense {

/// Integer cell coordinates.
using Cell = Eigen::Vector3i;

/// The part [t0, t1] ⊆ [0, 1] of segment a -> b inside the box [lo, hi); false when it misses the box.
inline bool clipSegment(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Vec3 d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] >= hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k];
    double tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

/// Calls visit(cell) for every cell of the grid (minimum corner `origin`, edge `res`, `dims` cells) that the
/// segment a -> b passes through, from a's end to b's, each once, 6-connected; the segment is clipped to the
/// grid first. Returns the number of cells visited.
template <class Visit>
int traverseSegment(const Vec3& origin, double res, const Cell& dims, const Vec3& a, const Vec3& b, Visit&& visit) {
  const Vec3 hi = origin + dims.cast<double>() * res;
  double t0 = 0.0, t1 = 1.0;
  if (!clipSegment(a, b, origin, hi, t0, t1)) return 0;
  // Grid coordinates (cells of edge 1) of the clipped ends.
  const Vec3 ga = (a + t0 * (b - a) - origin) / res;
  const Vec3 gb = (a + t1 * (b - a) - origin) / res;
  Cell c, end, step;
  Vec3 t_max, t_delta;
  const Vec3 d = gb - ga;
  for (int k = 0; k < 3; ++k) {
    c[k] = std::clamp(static_cast<int>(std::floor(ga[k])), 0, dims[k] - 1);
    end[k] = std::clamp(static_cast<int>(std::floor(gb[k])), 0, dims[k] - 1);
    if (d[k] > 0.0) {
      step[k] = 1;
      t_max[k] = (c[k] + 1 - ga[k]) / d[k];
      t_delta[k] = 1.0 / d[k];
    } else if (d[k] < 0.0) {
      step[k] = -1;
      t_max[k] = (c[k] - ga[k]) / d[k];
      t_delta[k] = -1.0 / d[k];
    } else {
      step[k] = 0;
      t_max[k] = std::numeric_limits<double>::infinity();
      t_delta[k] = std::numeric_limits<double>::infinity();
    }
  }
  // Rounding may make the walk miss `end` by a cell; it never takes more steps than the L1 distance.
  const int max_steps = std::abs(end.x() - c.x()) + std::abs(end.y() - c.y()) + std::abs(end.z() - c.z());
  int visited = 0;
  for (int s = 0;; ++s) {
    visit(static_cast<const Cell&>(c));
    ++visited;
    if (s >= max_steps || c == end) break;
    int k = 0;
    if (t_max[1] < t_max[k]) k = 1;
    if (t_max[2] < t_max[k]) k = 2;
    if (step[k] == 0) break;
    c[k] += step[k];
    t_max[k] += t_delta[k];
    if (c[k] < 0 || c[k] >= dims[k]) break;
  }
  return visited;
}

}  // namespace omnitopo::dense
