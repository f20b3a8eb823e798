#include "omnitopo/planner/guide_progress.h"

#include "omnitopo/core/contract.h"
#include "omnitopo/core/segment.h"
#include "omnitopo/planner/local/front_end.h"

namespace omnitopo::planner {

std::size_t firstNextNode(const std::vector<Vec3>& path, const Vec3& p) {
  OMNITOPO_EXPECTS("EXPL-6", !path.empty());
  return nodeAfterNearestLeg(path, p);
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
