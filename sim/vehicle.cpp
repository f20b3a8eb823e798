#include "omnitopo/sim/vehicle.h"

#include <algorithm>
#include <cmath>

namespace omnitopo::sim {

Status VehicleConfig::validate() const {
  if (!(radius >= 0.0) || !std::isfinite(radius)) return Error{"must be a finite number of metres >= 0", "radius"};
  return Ok{};
}

SegmentCheck checkSegment(const GroundTruth& gt, const Vec3& a, const Vec3& b, double radius) {
  OMNITOPO_EXPECTS("SIM-4", a.allFinite() && b.allFinite() && radius >= 0.0);
  SegmentCheck out;
  out.last_free = a;
  out.min_clearance = std::numeric_limits<double>::infinity();
  const double length = (b - a).norm();
  const auto n = static_cast<std::size_t>(std::ceil(length / (0.5 * gt.resolution())));
  for (std::size_t i = 0; i <= n; ++i) {
    const double f = n == 0 ? 1.0 : static_cast<double>(i) / static_cast<double>(n);
    const Vec3 p = a + f * (b - a);
    out.min_clearance = std::min(out.min_clearance, gt.distance(p));
    if (!gt.isSphereFree(p, radius)) {
      out.collision = true;
      out.first_collision = p;
      out.fraction = f;
      break;
    }
    out.last_free = p;
  }
  OMNITOPO_ENSURES("SIM-4", !out.collision || !gt.isSphereFree(out.first_collision, radius));
  return out;
}

Vehicle::Vehicle(const VehicleConfig& cfg, const Vec3& start) : cfg_(cfg), position_(start) {
  OMNITOPO_EXPECTS("SIM-4", cfg.validate().ok() && start.allFinite());
}

SegmentCheck Vehicle::moveTo(const GroundTruth& gt, const Vec3& to) {
  const SegmentCheck check = checkSegment(gt, position_, to, cfg_.radius);
  min_clearance_ = std::min(min_clearance_, check.min_clearance);
  const Vec3 end = check.collision ? check.last_free : to;
  path_length_ += (end - position_).norm();
  position_ = end;
  if (check.collision) {
    ++collisions_;
    if (!first_collision_) first_collision_ = check.first_collision;
  }
  return check;
}

}  // namespace omnitopo::sim
