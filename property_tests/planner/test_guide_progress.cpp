// Progress along the node path of the optimised motion (spec/planner.md EXPL-6, planner/guide_progress.h).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/core/segment.h"
#include "omnitopo/planner/guide_progress.h"

using namespace omnitopo;
using namespace omnitopo::planner;

namespace {

Vec3 genPoint() { return Vec3(*rc::gen::inRange(-500, 500) / 100.0, *rc::gen::inRange(-500, 500) / 100.0, 0.0); }

}  // namespace

// spec: EXPL-6
TEST(GuideProgress, aPathFoldingBackPastAWallDoesNotSendTheVehicleBack) {
  // Out along y = 0, round the end of a wall on y = 0.4, back along y = 0.8. Flying the first leg 0.45 m off
  // it, the vehicle is nearer the last leg (0.35 m): the nearest leg would send it to the path's end, through
  // the wall. Passed nodes only: it still flies to the first corner.
  const std::vector<Vec3> path{Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 0.8, 0), Vec3(0, 0.8, 0)};
  const Vec3 flying(1.0, 0.45, 0.0);
  EXPECT_EQ(firstNextNode(path, flying), 3u);
  EXPECT_EQ(passNodes(path, flying, 1), 1u);
  EXPECT_DOUBLE_EQ(remainingFrom(path, flying, 1), (Vec3(4, 0, 0) - flying).norm() + 0.8 + 4.0);
  // Round the corner it moves on, one node at a time.
  EXPECT_EQ(passNodes(path, Vec3(4.1, 0.3, 0), 1), 2u);
  EXPECT_EQ(passNodes(path, Vec3(3.0, 0.85, 0), 2), 3u);
}

// spec: EXPL-6
RC_GTEST_PROP(GuideProgress, theNextNodeNeverGoesBackAndStaysOnThePath, ()) {
  std::vector<Vec3> path(static_cast<std::size_t>(*rc::gen::inRange(1, 6)));
  for (Vec3& p : path) p = genPoint();
  std::size_t next = firstNextNode(path, genPoint());
  const bool in_range = path.size() == 1 ? next == 0 : next >= 1 && next < path.size();
  RC_ASSERT(in_range);
  const int steps = *rc::gen::inRange(1, 20);
  for (int k = 0; k < steps; ++k) {
    const Vec3 p = genPoint();
    const std::size_t moved = passNodes(path, p, next);
    RC_ASSERT(moved >= next);
    RC_ASSERT(moved < path.size());
    // Every node passed was passed by the rule: p nearer the leg after it than the leg to it.
    for (std::size_t n = next; n < moved; ++n)
      RC_ASSERT(distanceToSegment(p, path[n], path[n + 1]) < distanceToSegment(p, path[n - 1], path[n]));
    RC_ASSERT(remainingFrom(path, p, moved) >= (path[moved] - p).norm());
    next = moved;
  }
}

// spec: EXPL-6
TEST(GuideProgress, aVehicleOnANodeHasTheRestOfThePathLeft) {
  const std::vector<Vec3> path{Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(3, 4, 0)};
  EXPECT_EQ(firstNextNode(path, path[0]), 1u);
  EXPECT_DOUBLE_EQ(remainingFrom(path, path[0], 1), 7.0);
  EXPECT_EQ(passNodes(path, Vec3(3, 0.5, 0), 1), 2u);
  EXPECT_DOUBLE_EQ(remainingFrom(path, path[2], 2), 0.0);
  EXPECT_EQ(firstNextNode({Vec3(1, 2, 3)}, Vec3::Zero()), 0u);
  EXPECT_EQ(passNodes({Vec3(1, 2, 3)}, Vec3::Zero(), 0), 0u);
}
