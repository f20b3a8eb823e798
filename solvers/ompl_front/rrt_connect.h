#pragma once
// The front end's way around a blocked segment (spec/local.md LOCAL-3): OMPL's RRT-Connect in a box, with a
// validity test the caller gives, seeded per call (its own sampler seed, not OMPL's global one) and bounded
// in iterations (deterministic) and, as a safety net only, in time.

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"

namespace omnitopo::ompl_front {

/// Limits and seed of one search.
struct RrtConfig {
  std::uint32_t seed = 1;            ///< sampler seed (> 0): the same seed and problem give the same path
  int max_iterations = 3000;         ///< planner iterations; the deterministic bound
  double max_time_s = 0.05;          ///< safety bound on wall time; a search cut by it may differ run to run
  double range_m = 0.6;              ///< longest tree edge, metres
  double check_resolution_m = 0.05;  ///< motions are checked every this many metres
  /// Names the bad field.
  Status validate() const;
};

/// A valid path from start to goal inside bounds (both ends included, shortcut greedily), or an Error when
/// either end is invalid or no path was found within the limits. `valid` must be deterministic.
Result<std::vector<Vec3>> findPath(const Vec3& start, const Vec3& goal, const Eigen::AlignedBox3d& bounds,
                                   const std::function<bool(const Vec3&)>& valid, const RrtConfig& cfg);

/// Every point of the segment a-b, checked every `resolution` metres (both ends included), is valid.
bool segmentValid(const Vec3& a, const Vec3& b, const std::function<bool(const Vec3&)>& valid, double resolution);

}  // namespace omnitopo::ompl_front
