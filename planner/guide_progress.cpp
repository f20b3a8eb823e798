#include "planner/guide_progress.h"

#include <algorithm>
#include <limits>

#include "core/contract.h"

namespace omnitopo::planner {

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double u = d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + u * d - p).norm();
}

std::size_t firstNextNode(const std::vector<Vec3>& path, const Vec3& p) {
  OMNITOPO_EXPECTS("EXPL-6", !path.empty());
  std::size_t next = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    if (const double d = distanceToSegment(p, path[k], path[k + 1]); d < best) {
      best = d;
      next = k + 1;
    }
  return next;
}

std::size_t passNodes(const std::vector<Vec3>& path, const Vec3& p, std::size_t next) {
  OMNITOPO_EXPECTS("EXPL-6", path.size() == 1 ? next == 0 : next >= 1 && next < path.size());
  while (next + 1 < path.size() &&
         distanceToSegment(p, path[next], path[next + 1]) < distanceToSegment(p, path[next - 1], path[next]))
    ++next;
  return next;
}

double remainingFrom(const std::vector<Vec3>& path, const Vec3& p, std::size_t next) {
  OMNITOPO_EXPECTS("EXPL-6", next < path.size());
  double rest = (path[next] - p).norm();
  for (std::size_t k = next; k + 1 < path.size(); ++k) rest += (path[k + 1] - path[k]).norm();
  return rest;
}

}  // namespace omnitopo::planner
