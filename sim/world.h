#pragma once
// The world model: exploration box, start, and the solid geometry the ground truth is built from.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/sim/geometry.h"

namespace omnitopo::sim {

/// A world: everything in the world frame, metres. Occupied space is the union of the obstacles; when `solid`
/// is set, everything outside the carved passages and free boxes is rock as well (tunnels).
struct World {
  std::string name;                   ///< world name (from the file or the generator)
  Box bounds;                         ///< the exploration box; coverage counts only cells inside it
  Vec3 start = Vec3::Zero();          ///< start position of the vehicle (free space)
  bool solid = false;                 ///< true: space is rock except the carved passages / free_boxes
  std::vector<Passage> passages;      ///< free space carved into the rock (solid worlds only)
  std::vector<Box> free_boxes;        ///< free space carved into the rock (solid worlds only)
  std::vector<Box> boxes;             ///< solid boxes
  std::vector<Cylinder> cylinders;    ///< solid vertical cylinders
  std::vector<Point3f> points_W;      ///< occupied points of a point-cloud map (one occupied cell each)
  std::vector<Triangle> triangles_W;  ///< surface triangles of a mesh map

  /// Bounds valid (finite, min < max on every axis) and start finite and inside the bounds; names the field.
  Status validate() const;
  /// Bytes held by the geometry containers (capacity).
  std::size_t memoryBytes() const;
};

/// Exact distance from p to the nearest solid geometry of the world (primitives, points, triangles, and the
/// rock of a solid world), metres; 0 inside. O(size of the world).
double distanceToGeometry(const World& world, const Vec3& p);

/// What the start is too close to: the kind of geometry, its index within that kind, and the distance.
struct StartConflict {
  /// Which geometry: the rock of a solid world (no index), or an element of boxes, cylinders, points_W or
  /// triangles_W.
  enum class Kind { Rock, Box, Cylinder, Point, Triangle } kind = Kind::Rock;  ///< what the start is too close to
  std::size_t index = 0;  ///< index into boxes, cylinders, points_W or triangles_W
  double distance = 0.0;  ///< metres from the start
  /// "box 3", "map point 17", ...
  std::string describe() const;
};

/// The first geometry closer than `radius` (metres) to the start, exactly; nullopt when the start is clear.
std::optional<StartConflict> findStartConflict(const World& world, double radius);

/// The start is at least `radius` (metres) from all solid geometry, exactly (not on a grid); the error names
/// the obstacle that is too close.
Status checkStartClear(const World& world, double radius);

}  // namespace omnitopo::sim
