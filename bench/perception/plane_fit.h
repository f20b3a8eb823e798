#pragma once
// Planes in a cloud, for the planarity figures on the real ITBT frames: a seeded RANSAC with a constraint on the
// normal, refitted by least squares on its inliers.

#include <cstdint>
#include <optional>
#include <vector>

#include "omnitopo/core/frame.h"

namespace omnitopo::bench_perception {

/// n . p = d, |n| = 1.
struct Plane {
  Vec3 n = Vec3::UnitZ();
  double d = 0.0;
  double distance(const Vec3& p) const { return n.dot(p) - d; }
};

/// Which normals a plane may have: within max_tilt_deg of `axis` (vertical: 90 degrees from it when `across`).
struct NormalRule {
  Vec3 axis = Vec3::UnitZ();
  bool across = false;  ///< true: the normal is perpendicular to axis within the tilt (a wall for axis z)
  double max_tilt_deg = 15.0;
};

/// The plane with the most points within `threshold` metres, from `iterations` random triples of points (seed),
/// refitted on those points; nullopt when none has min_inliers.
std::optional<Plane> ransacPlane(const std::vector<Vec3>& pts, const NormalRule& rule, double threshold,
                                 std::size_t min_inliers, int iterations, std::uint64_t seed);

/// The least-squares plane through points (smallest eigenvector of their covariance).
Plane fitPlane(const std::vector<Vec3>& pts);

/// Root mean square of the distances of pts to the plane.
double rmsResidual(const std::vector<Vec3>& pts, const Plane& plane);

}  // namespace omnitopo::bench_perception
