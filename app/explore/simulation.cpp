#include "omnitopo/app/explore/simulation.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "omnitopo/app/explore/run_identity.h"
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

  // Everything a later frame reads, for a checkpoint between two frames (CKPT-3).
  void saveState(StateWriter& out) const {
    out.u64(frame_index_);
    out.u64(depth_->frameIndex());
    out.f64(t_);
    out.f64(next_progress_);
    out.vec3(prev_);
    out.vec3(prev_v_);
    vehicle_.saveState(out);
    tracker_.saveState(out);
    out.f64(rec_.sim_time_s);
    out.f64(rec_.min_clearance_m);
    out.f64(rec_.max_speed);
    out.f64(rec_.max_acc);
    out.vector(rec_.progress, [](StateWriter& w, const ProgressRow& r) {
      w.f64(r.sim_time_s);
      w.f64(r.coverage);
      w.f64(r.explored_volume_m3);
      w.f64(r.path_length_m);
      w.u64(r.waypoints);
      w.u64(r.frontiers);
    });
    out.vector(rec_.flown, [](StateWriter& w, const Vec3& p) { w.vec3(p); });
  }

  void loadState(StateReader& in) {
    frame_index_ = static_cast<std::size_t>(in.u64("sim.frame_index"));
    depth_->resumeAt(in.u64("sim.sensor_frame_index"));
    t_ = in.finite("sim.t");
    next_progress_ = in.finite("sim.next_progress");
    prev_ = in.finiteVec3("sim.prev");
    prev_v_ = in.finiteVec3("sim.prev_v");
    vehicle_.loadState(in);
    tracker_.loadState(in);
    rec_.sim_time_s = in.finite("sim.sim_time_s");
    rec_.min_clearance_m = in.f64("sim.min_clearance_m");
    rec_.max_speed = in.finite("sim.max_speed");
    rec_.max_acc = in.finite("sim.max_acc");
    in.vector(rec_.progress, "sim.progress", 48, [](StateReader& r, ProgressRow& row) {
      row.sim_time_s = r.finite("sim.progress");
      row.coverage = r.finite("sim.progress");
      row.explored_volume_m3 = r.finite("sim.progress");
      row.path_length_m = r.finite("sim.progress");
      row.waypoints = static_cast<std::size_t>(r.u64("sim.progress"));
      row.frontiers = static_cast<std::size_t>(r.u64("sim.progress"));
    });
    in.vector(rec_.flown, "sim.flown", 24, [](StateReader& r, Vec3& p) { p = r.finiteVec3("sim.flown"); });
    if (in.ok() && frame_index_ == 0) in.failAt("a checkpoint is taken after a frame", "sim.frame_index");
    if (in.ok() && !gt_.inGrid(gt_.cellOf(vehicle_.position())))
      in.failAt("the vehicle is outside the world", "vehicle.position");
  }

  /// The stamp of the next frame, seconds.
  double nextStamp() const { return static_cast<double>(frame_index_) * period_; }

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

void saveLoop(StateWriter& out, const harness::LoopRecord& loop) {
  out.u64(loop.iterations);
  out.vector(loop.timings, [](StateWriter& w, const planner::IterationTiming& t) {
    w.f64(t.map_update_ms);
    w.f64(t.global_path_ms);
    w.f64(t.local_traj_ms);
    w.f64(t.total_ms);
  });
  out.u64(loop.peak_memory.graph);
  out.u64(loop.peak_memory.local_grid);
}

harness::LoopRecord loadLoop(StateReader& in) {
  harness::LoopRecord loop;
  loop.iterations = static_cast<std::size_t>(in.u64("loop.iterations"));
  in.vector(loop.timings, "loop.timings", 32, [](StateReader& r, planner::IterationTiming& t) {
    t.map_update_ms = r.f64("loop.timings");
    t.global_path_ms = r.f64("loop.timings");
    t.local_traj_ms = r.f64("loop.timings");
    t.total_ms = r.f64("loop.timings");
  });
  loop.peak_memory.graph = static_cast<std::size_t>(in.u64("loop.peak_memory"));
  loop.peak_memory.local_grid = static_cast<std::size_t>(in.u64("loop.peak_memory"));
  if (in.ok() && loop.timings.size() != loop.iterations) in.failAt("one timing per iteration", "loop.timings");
  return loop;
}

}  // namespace

Result<RunRecord> simulate(const sim::World& world, const sim::GroundTruth& gt, sim::CoverageTracker& tracker,
                           planner::ExplorationPolicy& policy, const RunConfig& cfg, const NodeCounts& counts,
                           const ProgressFn& progress, harness::CommandSink* recorder,
                           const Checkpointing* checkpoints) {
  if (Status s = cfg.validate(); !s) return s.error();
  if (checkpoints && cfg.depth.source != DepthKind::Raycast)
    return Error{"checkpoints need the ray-cast depth source (the stereo source's state is not checkpointed)",
                 "depth.source"};
  auto depth = makeDepthSource(cfg.depth, cfg.sensor);
  if (!depth) return depth.error();
  RunRecord rec;
  SimulatedDrone drone(world, gt, tracker, cfg, std::move(depth.value()), counts, progress, rec);
  const RunIdentity identity = checkpoints ? identify(world, gt, cfg) : RunIdentity{};
  harness::LoopRecord resumed;
  if (checkpoints && !checkpoints->resume.empty()) {
    const std::vector<std::uint8_t>& bytes = checkpoints->resume;
    StateReader in(bytes.data(), bytes.size(), checkpoints->resume_offset);
    if (Status s = checkIdentity(in, identity); !s) return s.error();
    drone.loadState(in);
    resumed = loadLoop(in);
    if (!in.ok()) return in.error();
    OMNITOPO_EXPECTS("CKPT-3", static_cast<bool>(checkpoints->load_policy));
    if (Status s = checkpoints->load_policy(in); !s) return s.error();
    if (in.remaining() != 0)
      return Error{std::to_string(in.remaining()) + " bytes follow the state",
                   "checkpoint byte " + std::to_string(in.offset())};
    OMNITOPO_ENSURES("CKPT-3", resumed.iterations == resumed.timings.size());
    rec.resumed_at_s = drone.nextStamp();
  }
  double next_checkpoint = 0.0;
  if (checkpoints && checkpoints->save) {
    OMNITOPO_EXPECTS("CKPT-3", checkpoints->every_s > 0.0 && checkpoints->save_policy);
    next_checkpoint = (std::floor(drone.nextStamp() / checkpoints->every_s) + 1.0) * checkpoints->every_s;
  }
  const harness::BetweenFrames between = [&](const harness::LoopRecord& so_far) {
    if (!checkpoints || !checkpoints->save || drone.nextStamp() < next_checkpoint)
      return harness::SinkVerdict::Continue;
    while (next_checkpoint <= drone.nextStamp()) next_checkpoint += checkpoints->every_s;
    StateWriter out;
    saveIdentity(out, identity);
    drone.saveState(out);
    saveLoop(out, so_far);
    checkpoints->save_policy(out);
    if (checkpoints->save(out.bytes(), drone.nextStamp())) return harness::SinkVerdict::Continue;
    rec.interrupted = true;
    return harness::SinkVerdict::Stop;
  };
  auto loop = [&]() -> Result<harness::LoopRecord> {
    if (!recorder) return harness::runExplorationLoop(drone, policy, drone, std::move(resumed), between);
    harness::TeeSink tee(drone, *recorder);
    return harness::runExplorationLoop(drone, policy, tee, std::move(resumed), between);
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
