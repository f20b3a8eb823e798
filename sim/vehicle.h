#pragma once
// The vehicle: a sphere moved kinematically along commanded positions, checked against the ground truth.
// A collision is reported and counted, never hidden.

#include <cstddef>
#include <limits>
#include <optional>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/core/state_bytes.h"
#include "omnitopo/sim/ground_truth.h"

namespace omnitopo::sim {

/// Vehicle body.
struct VehicleConfig {
  double radius = 0.15;  ///< metres, propeller guards included
  /// Names the bad field.
  Status validate() const;
};

/// Result of checking a straight motion of the vehicle sphere.
struct SegmentCheck {
  bool collision = false;               ///< some sample along the segment intersects an occupied cell
  Vec3 first_collision = Vec3::Zero();  ///< the first colliding sample (valid when collision)
  Vec3 last_free = Vec3::Zero();        ///< the last free sample before it (the start when it collides at once)
  double fraction = 1.0;                ///< position of first_collision along the segment, in [0, 1]
  double min_clearance = 0.0;           ///< smallest GroundTruth::distance over the samples, metres
};

/// Samples the segment a -> b every <= resolution / 2 (both ends included) and tests the sphere of radius r
/// at each sample; reports the first collision.
SegmentCheck checkSegment(const GroundTruth& gt, const Vec3& a, const Vec3& b, double radius);

/// A kinematic vehicle: moved to each commanded position in turn along a straight segment.
class Vehicle {
 public:
  /// Precondition: cfg.validate() is ok.
  Vehicle(const VehicleConfig& cfg, const Vec3& start);
  /// Where the vehicle is now (world frame, metres): the start, then where each move ended.
  const Vec3& position() const noexcept { return position_; }
  /// Moves toward `to`; on a collision the vehicle stops at the last free sample and the collision is
  /// counted and returned. `pose` for the sensor is position() with the heading given by the caller.
  SegmentCheck moveTo(const GroundTruth& gt, const Vec3& to);
  /// Collisions so far.
  std::size_t collisions() const noexcept { return collisions_; }
  /// The first collision point, if any.
  const std::optional<Vec3>& firstCollision() const noexcept { return first_collision_; }
  /// Distance flown so far, metres.
  double pathLength() const noexcept { return path_length_; }
  /// Smallest clearance seen along all moves, metres (GroundTruth::distance).
  double minClearance() const noexcept { return min_clearance_; }
  /// The configuration it was built with.
  const VehicleConfig& config() const noexcept { return cfg_; }
  /// Its state for a checkpoint (CKPT-3): position, collisions, path length, least clearance.
  void saveState(StateWriter& out) const;
  /// Replaces its state with saveState's bytes; faults are left in the reader.
  void loadState(StateReader& in);

 private:
  VehicleConfig cfg_;
  Vec3 position_;
  std::size_t collisions_ = 0;
  std::optional<Vec3> first_collision_;
  double path_length_ = 0.0;
  double min_clearance_ = std::numeric_limits<double>::infinity();
};

}  // namespace omnitopo::sim
