#pragma once
// The point of a line segment nearest a point, and the distance to it, for Eigen vectors of any fixed size (2-D
// and 3-D callers).

#include <algorithm>

namespace omnitopo {

/// The point of the segment a-b nearest p; a when a = b.
template <typename V>
V closestPointOnSegment(const V& p, const V& a, const V& b) {
  const V ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

/// Distance from p to the segment a-b, metres; |p - a| when a = b.
template <typename V>
double distanceToSegment(const V& p, const V& a, const V& b) {
  return (p - closestPointOnSegment(p, a, b)).norm();
}

}  // namespace omnitopo
