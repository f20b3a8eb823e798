#include "app/explore/simulation.h"

#include <algorithm>
#include <cmath>

#include "sim/sensor.h"
#include "sim/vehicle.h"

namespace omnitopo::explore {

Result<RunRecord> simulate(const sim::World& world, const sim::GroundTruth& gt, sim::CoverageTracker& tracker,
                           planner::ExplorationPolicy& policy, const RunConfig& cfg, const NodeCounts& counts,
                           const ProgressFn& progress) {
  if (Status s = cfg.validate(); !s) return s.error();
  sim::DepthSensor sensor(cfg.sensor);
  sim::Vehicle vehicle(cfg.vehicle, world.start);
  RunRecord rec;
  const double period = cfg.sensor.periodS();
  const int substeps = std::max(1, static_cast<int>(std::ceil(period / cfg.sim.physics_step_s - 1e-9)));
  const double dt = period / substeps;
  double next_progress = 0.0;
  Vec3 prev = world.start, prev_v = Vec3::Zero();
  rec.min_clearance_m = gt.distance(world.start);

  auto addProgress = [&](double t) {
    ProgressRow row{t, tracker.coverage(), tracker.exploredVolumeM3(), vehicle.pathLength(), 0, 0};
    if (counts) std::tie(row.waypoints, row.frontiers) = counts();
    rec.progress.push_back(row);
  };

  for (std::size_t frame_index = 0;; ++frame_index) {
    const double t = static_cast<double>(frame_index) * period;
    if (t > cfg.sim.max_sim_time_s) {
      rec.timed_out = true;
      break;
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = vehicle.position();
    const Frame frame = sensor.capture(gt, pose, t, &tracker);
    auto step = policy.step(frame);
    if (!step.ok())
      return Error{step.error().message, "frame " + std::to_string(frame_index) + ": " + step.error().where};
    ++rec.iterations;
    rec.timings.push_back(step.value().timing);
    rec.peak_memory.graph = std::max(rec.peak_memory.graph, step.value().memory.graph);
    rec.peak_memory.local_grid = std::max(rec.peak_memory.local_grid, step.value().memory.local_grid);
    rec.flown.push_back(vehicle.position());
    rec.sim_time_s = t;
    if (t >= next_progress) {
      addProgress(t);
      next_progress += cfg.sim.progress_period_s;
    }
    if (progress) progress(t, tracker.coverage());
    if (step.value().command.finished) {
      rec.finished = true;
      break;
    }
    const planner::Trajectory& traj = step.value().command.trajectory;
    bool collided = false;
    for (int k = 1; k <= substeps && !collided; ++k) {
      const double tau = t + k * dt;
      const sim::SegmentCheck check = vehicle.moveTo(gt, traj.position(tau));
      rec.min_clearance_m = std::min(rec.min_clearance_m, check.min_clearance);
      const Vec3 p = vehicle.position();
      const Vec3 v = (p - prev) / dt;
      rec.max_speed = std::max(rec.max_speed, v.norm());
      rec.max_acc = std::max(rec.max_acc, ((v - prev_v) / dt).norm());
      prev = p;
      prev_v = v;
      collided = check.collision;
    }
    if (collided) {
      rec.sim_time_s = t + period;
      break;
    }
  }
  rec.collisions = vehicle.collisions();
  rec.first_collision = vehicle.firstCollision();
  rec.path_length_m = vehicle.pathLength();
  rec.coverage = tracker.coverage();
  rec.explored_volume_m3 = tracker.exploredVolumeM3();
  rec.reachable_volume_m3 = tracker.reachableVolumeM3();
  addProgress(rec.sim_time_s);
  return rec;
}

}  // namespace omnitopo::explore
