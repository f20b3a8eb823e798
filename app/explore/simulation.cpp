#include "omnitopo/app/explore/simulation.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "omnitopo/sim/sensor.h"
#include "omnitopo/sim/vehicle.h"

namespace omnitopo::explore {

namespace {

// The simulator behind the loop's two interfaces: its depth source captures each frame at the vehicle's true pose, and
// its vehicle flies each command for one sensor period, checked against ground truth at every physics step.
// Everything the report needs from the simulator's side (coverage, collisions, the flown motion) is kept here.
class SimulatedDrone final : public harness::FrameSource, public harness::CommandSink {
 public:
  SimulatedDrone(const sim::World& world, const sim::GroundTruth& gt, sim::CoverageTracker& tracker,
                 const RunConfig& cfg, std::unique_ptr<DepthSource> depth, const NodeCounts& counts,
                 const ProgressFn& progress, RunRecord& rec)
      : gt_(gt),
        tracker_(tracker),
        cfg_(cfg),
        counts_(counts),
        progress_(progress),
        rec_(rec),
        depth_(std::move(depth)),
        vehicle_(sim::VehicleConfig{cfg.vehicle.radius}, world.start),
        period_(cfg.sensor.periodS()),
        substeps_(std::max(1, static_cast<int>(std::ceil(period_ / cfg.sim.physics_step_s - 1e-9)))),
        dt_(period_ / substeps_),
        prev_(world.start) {
    rec_.min_clearance_m = gt.distance(world.start);
  }

  std::optional<Frame> next() override {
    const double t = static_cast<double>(frame_index_) * period_;
    if (t > cfg_.sim.max_sim_time_s) {
      rec_.timed_out = true;
      return std::nullopt;
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = vehicle_.position();
    t_ = t;
    ++frame_index_;
    return depth_->capture(gt_, pose, t, &tracker_);
  }

  harness::SinkVerdict send(const Frame&, const planner::Step& step) override {
    rec_.flown.push_back(vehicle_.position());
    rec_.sim_time_s = t_;
    if (t_ >= next_progress_) {
      addProgress(t_);
      next_progress_ += cfg_.sim.progress_period_s;
    }
    if (progress_) progress_(t_, tracker_.coverage());
    if (step.command.finished) return harness::SinkVerdict::Continue;
    const planner::Trajectory& traj = step.command.trajectory;
    for (int k = 1; k <= substeps_; ++k) {
      const sim::SegmentCheck check = vehicle_.moveTo(gt_, traj.position(t_ + k * dt_));
      rec_.min_clearance_m = std::min(rec_.min_clearance_m, check.min_clearance);
      const Vec3 p = vehicle_.position();
      const Vec3 v = (p - prev_) / dt_;
      rec_.max_speed = std::max(rec_.max_speed, v.norm());
      rec_.max_acc = std::max(rec_.max_acc, ((v - prev_v_) / dt_).norm());
      prev_ = p;
      prev_v_ = v;
      if (check.collision) {
        rec_.sim_time_s = t_ + period_;
        return harness::SinkVerdict::Stop;
      }
    }
    return harness::SinkVerdict::Continue;
  }

  // The closing figures, after the loop.
  void finish() {
    rec_.collisions = vehicle_.collisions();
    rec_.first_collision = vehicle_.firstCollision();
    rec_.path_length_m = vehicle_.pathLength();
    rec_.coverage = tracker_.coverage();
    rec_.explored_volume_m3 = tracker_.exploredVolumeM3();
    rec_.reachable_volume_m3 = tracker_.reachableVolumeM3();
    rec_.depth = depth_->stats();
    addProgress(rec_.sim_time_s);
  }

 private:
  void addProgress(double t) {
    ProgressRow row{t, tracker_.coverage(), tracker_.exploredVolumeM3(), vehicle_.pathLength(), 0, 0};
    if (counts_) std::tie(row.waypoints, row.frontiers) = counts_();
    rec_.progress.push_back(row);
  }

  const sim::GroundTruth& gt_;
  sim::CoverageTracker& tracker_;
  const RunConfig& cfg_;
  const NodeCounts& counts_;
  const ProgressFn& progress_;
  RunRecord& rec_;
  std::unique_ptr<DepthSource> depth_;
  sim::Vehicle vehicle_;
  const double period_;
  const int substeps_;
  const double dt_;
  std::size_t frame_index_ = 0;
  double t_ = 0.0;  // the stamp of the frame being flown
  double next_progress_ = 0.0;
  Vec3 prev_, prev_v_ = Vec3::Zero();
};

}  // namespace

Result<RunRecord> simulate(const sim::World& world, const sim::GroundTruth& gt, sim::CoverageTracker& tracker,
                           planner::ExplorationPolicy& policy, const RunConfig& cfg, const NodeCounts& counts,
                           const ProgressFn& progress, harness::CommandSink* recorder) {
  if (Status s = cfg.validate(); !s) return s.error();
  auto depth = makeDepthSource(cfg.depth, cfg.sensor);
  if (!depth) return depth.error();
  RunRecord rec;
  SimulatedDrone drone(world, gt, tracker, cfg, std::move(depth.value()), counts, progress, rec);
  auto loop = [&]() -> Result<harness::LoopRecord> {
    if (!recorder) return harness::runExplorationLoop(drone, policy, drone);
    harness::TeeSink tee(drone, *recorder);
    return harness::runExplorationLoop(drone, policy, tee);
  }();
  if (!loop.ok()) return loop.error();
  rec.finished = loop.value().finished;
  rec.iterations = loop.value().iterations;
  rec.timings = std::move(loop.value().timings);
  rec.peak_memory = loop.value().peak_memory;
  drone.finish();
  return rec;
}

}  // namespace omnitopo::explore
