#include "omnitopo/sim/geometry.h"

#include <algorithm>
#include <cmath>

#include "omnitopo/core/segment.h"

namespace omnitopo::sim {

double distanceToBox(const Vec3& p, const Box& box) {
  const Vec3 below = (box.min - p).cwiseMax(0.0);
  const Vec3 above = (p - box.max).cwiseMax(0.0);
  return (below + above).norm();
}

double distanceToCylinder(const Vec3& p, const Cylinder& cyl) {
  const double radial = std::max(0.0, (p.head<2>() - cyl.center).norm() - cyl.radius);
  const double axial = std::max({0.0, cyl.z_min - p.z(), p.z() - cyl.z_max});
  return std::hypot(radial, axial);
}

double clearanceInPassage(const Vec3& p, const Passage& passage) {
  const double radial = passage.half_width - distanceToSegment(Eigen::Vector2d(p.head<2>()), passage.a, passage.b);
  const double axial = std::min(p.z() - passage.z_min, passage.z_max - p.z());
  return std::min(radial, axial);
}

double distanceToTriangle(const Vec3& p, const Triangle& tri) {
  // Ericson, Real-Time Collision Detection 5.1.5: closest point on a triangle by Voronoi regions.
  const Vec3 a = tri.v[0].cast<double>();
  const Vec3 b = tri.v[1].cast<double>();
  const Vec3 c = tri.v[2].cast<double>();
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.norm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return (p - (a + v * ab)).norm();
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return (p - (a + w * ac)).norm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (p - (b + w * (c - b))).norm();
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0.0)) {  // degenerate triangle: distance to its longest edge
    return std::min({distanceToSegment(p, a, b), distanceToSegment(p, b, c), distanceToSegment(p, a, c)});
  }
  const double v = vb / denom;
  const double w = vc / denom;
  return (p - (a + ab * v + ac * w)).norm();
}

}  // namespace omnitopo::sim
