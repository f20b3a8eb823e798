#include "omnitopo/planner/vehicle_limits.h"

#include <cmath>

namespace omnitopo::planner {

Status VehicleLimits::validate() const {
  if (!(std::isfinite(v_max) && v_max > 0.0)) return Error{"must be finite and positive", "vehicle.v_max"};
  if (!(std::isfinite(a_max) && a_max > 0.0)) return Error{"must be finite and positive", "vehicle.a_max"};
  if (!(std::isfinite(radius) && radius >= 0.0)) return Error{"must be finite and ≥ 0", "vehicle.radius"};
  return Ok{};
}

}  // namespace omnitopo::planner
