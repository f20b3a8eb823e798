#pragma once
// Progress along the node path the optimised motion flies (spec/planner.md EXPL-6): the node the vehicle flies
// to next moves on only past nodes it has passed, never back, so that a path that folds back past a wall (a
// later leg nearer the vehicle than the leg it flies) cannot send it the wrong way.

#include <cstddef>
#include <vector>

#include "omnitopo/core/frame.h"

namespace omnitopo::planner {

/// The node to fly to when a path (≥ 1 node) is new: the one after the leg nearest p (lowest on ties); 0 for a
/// path of one node.
std::size_t firstNextNode(const std::vector<Vec3>& path, const Vec3& p);

/// `next` moved on past every node p has passed: while p is nearer the leg after path[next] than the leg to
/// it. Precondition: next is 0 for a path of one node, else in [1, size).
std::size_t passNodes(const std::vector<Vec3>& path, const Vec3& p, std::size_t next);

/// |p - path[next]| plus the length of the path after path[next], metres. Precondition: next < size.
double remainingFrom(const std::vector<Vec3>& path, const Vec3& p, std::size_t next);

}  // namespace omnitopo::planner
