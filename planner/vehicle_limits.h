#pragma once
// The vehicle's physical limits, one value passed to everything that needs them (the explorer, the local planner
// and its certificate, the follower, the dense baseline, the simulator's collision sphere), so that no copy can
// disagree with another.

#include "omnitopo/core/result.h"

namespace omnitopo::planner {

/// What the vehicle can do and how big it is; validate() before use. Defaults: the paper's 2 m/s, 2 m/s².
struct VehicleLimits {
  double v_max = 2.0;    ///< m/s, never exceeded by a flown trajectory
  double a_max = 2.0;    ///< m/s², never exceeded by a flown trajectory
  double radius = 0.15;  ///< metres, propeller guards included: the collision sphere and the certified clearance
  /// Names the bad field (vehicle.v_max, vehicle.a_max, vehicle.radius).
  Status validate() const;
  /// Metres to come to rest from `speed` (m/s) at a_max.
  double brakingDistance(double speed) const { return speed * speed / (2.0 * a_max); }
};

}  // namespace omnitopo::planner
