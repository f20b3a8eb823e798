#include "omnitopo/planner/motion.h"

#include "omnitopo/planner/follower_motion.h"
#include "omnitopo/planner/optimised_motion.h"

namespace omnitopo::planner {

Motion::Motion(const VehicleLimits& limits, std::function<double()> clock)
    : limits_(limits), clock_(std::move(clock)) {}

void Motion::brake(double t) {
  const Vec3 p0 = trajectory_.position(t), v0 = trajectory_.velocity(t);
  trajectory_ = trajectory_.brakeAt(t, limits_.a_max);
  OMNITOPO_ENSURES("EXPL-4",
                   (trajectory_.position(t) - p0).norm() < 1e-9 && (trajectory_.velocity(t) - v0).norm() < 1e-9);
}

void Motion::halt(const Vec3& position, double t) {
  const bool moving = trajectory_.velocity(t).norm() > 0.0;
  trajectory_ = moving ? trajectory_.brakeAt(t, limits_.a_max) : Trajectory::hold(position, t);
}

Result<std::unique_ptr<Motion>> makeMotion(const ExplorerConfig& cfg, const VehicleLimits& limits,
                                           std::function<double()> clock) {
  if (cfg.local_motion == LocalMotion::Follower)
    return std::unique_ptr<Motion>(std::make_unique<FollowerMotion>(cfg, limits, std::move(clock)));
  auto lp = LocalPlanner::create(cfg.local, limits, clock);
  if (!lp.ok()) return lp.error();
  return std::unique_ptr<Motion>(std::make_unique<OptimisedMotion>(cfg, limits, std::move(lp).value(), clock));
}

}  // namespace omnitopo::planner
