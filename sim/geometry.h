#pragma once
// Solid shapes a world is made of, in the world frame, metres.

#include <array>

#include <Eigen/Core>

#include "omnitopo/core/frame.h"

namespace omnitopo::sim {

/// An axis-aligned box [min, max] (world frame, metres).
struct Box {
  Vec3 min = Vec3::Zero();  ///< lowest corner
  Vec3 max = Vec3::Zero();  ///< highest corner
};

/// A vertical cylinder: disc of `radius` around `center` (x, y), from z_min to z_max (metres).
struct Cylinder {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< axis position (x, y), metres
  double radius = 0.0;                               ///< metres
  double z_min = 0.0;                                ///< bottom face height, metres
  double z_max = 0.0;                                ///< top face height, metres
};

/// A vertical slab around the segment a-b (x, y) with rounded ends: the points within half_width of the
/// segment in x-y, from z_min to z_max. Used for corridors carved into solid rock.
struct Passage {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  ///< one end of the centre line (x, y), metres
  Eigen::Vector2d b = Eigen::Vector2d::Zero();  ///< the other end (x, y), metres
  double half_width = 0.0;                      ///< metres from the centre line to the wall
  double z_min = 0.0;                           ///< floor height, metres
  double z_max = 0.0;                           ///< ceiling height, metres
};

/// A triangle of a surface mesh (world frame after the map transform, metres).
struct Triangle {
  std::array<Point3f, 3> v{Point3f::Zero(), Point3f::Zero(), Point3f::Zero()};  ///< the three vertices
};

/// Euclidean distance from p to the box (0 inside).
double distanceToBox(const Vec3& p, const Box& box);
/// Euclidean distance from p to the solid cylinder (0 inside).
double distanceToCylinder(const Vec3& p, const Cylinder& cyl);
/// Signed clearance of p inside the passage: distance to its boundary, negative outside.
double clearanceInPassage(const Vec3& p, const Passage& passage);
/// Euclidean distance from p to the triangle (as a closed surface patch).
double distanceToTriangle(const Vec3& p, const Triangle& tri);

}  // namespace omnitopo::sim
