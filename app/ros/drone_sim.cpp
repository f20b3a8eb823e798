#include "omnitopo/app/ros/drone_sim.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "omnitopo/app/bench/method_run.h"
#include "omnitopo/app/explore/run_config.h"
#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/sensor.h"
#include "omnitopo/sim/vehicle.h"
#include "omnitopo/sim/world_source.h"

namespace omnitopo::app_ros {

namespace {

class Simulated final : public DroneSim {
 public:
  Status init(const DroneSimConfig& c) {
    if (!(c.tracking_lag_s >= 0.0 && std::isfinite(c.tracking_lag_s)))
      return Error{"must be a non-negative number of seconds", "tracking_lag_s"};
    lag_ = c.tracking_lag_s;
    auto rc = c.config_file.empty() ? Result<explore::RunConfig>(explore::defaultRunConfig())
                                    : explore::loadRunConfig(c.config_file);
    if (!rc.ok()) return rc.error();
    cfg_ = rc.value();
    cfg_.setSeed(c.seed);
    if (Status s = cfg_.validate(); !s) return s.error();
    bench::WorldSpec spec;
    spec.name_or_path = c.world;
    auto world = bench::buildWorld(spec, c.seed, cfg_.vehicle.radius);
    if (!world.ok()) return world.error();
    world_ = std::move(world).value();
    auto gt = sim::GroundTruth::build(world_, cfg_.ground_truth);
    if (!gt.ok()) return gt.error();
    gt_.emplace(std::move(gt).value());
    if (Status s = sim::checkStartClear(world_, cfg_.vehicle.radius); !s) return s.error();
    auto reachable = sim::computeReachable(*gt_, world_.start, cfg_.vehicle.radius);
    if (!reachable.ok()) return reachable.error();
    tracker_.emplace(*gt_, std::move(reachable).value());
    sensor_.emplace(cfg_.sensor);
    vehicle_.emplace(sim::VehicleConfig{cfg_.vehicle.radius}, world_.start);
    sp_p_ = world_.start;
    min_clearance_ = gt_->distance(world_.start);
    return Ok{};
  }

  double sensorPeriodS() const override { return cfg_.sensor.periodS(); }
  double physicsStepS() const override { return cfg_.sim.physics_step_s; }
  double maxSimTimeS() const override { return cfg_.sim.max_sim_time_s; }
  Vec3 boundsMin() const override { return world_.bounds.min; }
  Vec3 boundsMax() const override { return world_.bounds.max; }
  double vehicleRadius() const override { return cfg_.vehicle.radius; }
  Vec3 position() const override { return vehicle_->position(); }
  Vec3 velocity() const override { return v_; }
  void setSetpoint(const Vec3& p, const Vec3& v) override {
    sp_p_ = p;
    sp_v_ = v;
  }
  bool step() override {
    if (collided_) return false;
    const double dt = cfg_.sim.physics_step_s;
    const Vec3 p = vehicle_->position();
    // First-order tracking with feed forward: the error decays with time constant lag (exact when lag is 0).
    const Vec3 target = lag_ > 0.0 ? Vec3(p + dt * (sp_v_ + (sp_p_ - p) / std::max(lag_, dt))) : sp_p_;
    const sim::SegmentCheck check = vehicle_->moveTo(*gt_, target);
    min_clearance_ = std::min(min_clearance_, check.min_clearance);
    v_ = (vehicle_->position() - p) / dt;
    collided_ = check.collision;
    return !collided_;
  }
  std::vector<Point3f> capture(double stamp_s) override {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = vehicle_->position();
    return sensor_->capture(*gt_, pose, stamp_s, &*tracker_).points_B;
  }
  double coverage() const override { return tracker_->coverage(); }
  std::size_t collisions() const override { return vehicle_->collisions(); }
  double pathLengthM() const override { return vehicle_->pathLength(); }
  double minClearanceM() const override { return min_clearance_; }

 private:
  explore::RunConfig cfg_ = explore::defaultRunConfig();
  sim::World world_;
  std::optional<sim::GroundTruth> gt_;
  std::optional<sim::CoverageTracker> tracker_;
  std::optional<sim::DepthSensor> sensor_;
  std::optional<sim::Vehicle> vehicle_;
  double lag_ = 0.1;
  Vec3 sp_p_ = Vec3::Zero(), sp_v_ = Vec3::Zero(), v_ = Vec3::Zero();
  double min_clearance_ = 0.0;
  bool collided_ = false;
};

}  // namespace

Result<std::unique_ptr<DroneSim>> DroneSim::create(const DroneSimConfig& cfg) {
  auto s = std::make_unique<Simulated>();
  if (Status st = s->init(cfg); !st) return st.error();
  return std::unique_ptr<DroneSim>(std::move(s));
}

}  // namespace omnitopo::app_ros
