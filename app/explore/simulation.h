#pragma once
// The simulation loop: the sensor captures a frame at the vehicle's true pose, the policy plans, the vehicle
// follows the command, checked against ground truth at every physics step; coverage is scored from ground
// truth, never from the planner. A collision ends the run and is reported.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "omnitopo/app/explore/run_config.h"
#include "omnitopo/core/state_bytes.h"
#include "omnitopo/harness/exploration_loop.h"
#include "omnitopo/planner/exploration_policy.h"
#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/world.h"

namespace omnitopo::explore {

/// One row of progress.csv.
struct ProgressRow {
  double sim_time_s = 0.0;
  double coverage = 0.0;
  double explored_volume_m3 = 0.0;
  double path_length_m = 0.0;
  std::size_t waypoints = 0, frontiers = 0;
};

/// What a run did, for the report.
struct RunRecord {
  bool finished = false;   ///< the policy declared completion
  bool timed_out = false;  ///< max_sim_time_s reached first
  std::size_t collisions = 0;
  std::optional<Vec3> first_collision;
  double sim_time_s = 0.0;
  double path_length_m = 0.0;
  double coverage = 0.0;
  double explored_volume_m3 = 0.0;
  double reachable_volume_m3 = 0.0;
  std::size_t iterations = 0;
  std::vector<planner::IterationTiming> timings;  ///< one per iteration
  planner::MapMemory peak_memory;                 ///< largest over the run, per field
  double max_speed = 0.0;                         ///< of the flown motion, finite differences at physics_step_s, m/s
  double max_acc = 0.0;                           ///< same, m/s²
  double min_clearance_m = 0.0;                   ///< smallest ground-truth clearance of the vehicle centre, metres
  std::vector<ProgressRow> progress;
  std::vector<Vec3> flown;             ///< vehicle positions, one per frame
  DepthStats depth;                    ///< what the stereo depth source did (zero for ray-cast depth)
  bool interrupted = false;            ///< a checkpoint's save hook ended the run (as a crash would), CKPT-3
  std::optional<double> resumed_at_s;  ///< the stamp of the first frame after the checkpoint resumed from, seconds
};

/// Checkpoints of a run and resuming from one (spec/checkpoint.md CKPT-3, CKPT-4). A checkpoint is taken between two
/// frames: the run's identity (CKPT-4), the simulator's state (frame index, vehicle, observed cells, the record so
/// far), the loop's record and the policy's state.
struct Checkpointing {
  double every_s = 0.0;  ///< simulated seconds between checkpoints, > 0 when save is set
  /// Writes the policy's state (the explorer's saveState); needed by save and by resume.
  std::function<void(StateWriter&)> save_policy;
  /// Reads what save_policy wrote into the policy.
  std::function<Status(StateReader&)> load_policy;
  /// Gets each checkpoint's payload and the sim time it resumes at; false ends the run there (an interruption).
  std::function<bool(const std::vector<std::uint8_t>& payload, double sim_time_s)> save;
  /// When not empty: the payload of the checkpoint this run resumes from.
  std::vector<std::uint8_t> resume;
  std::size_t resume_offset = 0;  ///< where the payload starts in its file, so that errors name the file's byte
};

/// Per-iteration graph counts a progress row needs (waypoints, frontiers) from the policy, if it has them.
using NodeCounts = std::function<std::pair<std::size_t, std::size_t>()>;
/// Called after each frame with the sim time and coverage (for a progress bar).
using ProgressFn = std::function<void(double sim_time_s, double coverage)>;

/// Runs `policy` in `world` until it finishes, collides or the time runs out: harness::runExplorationLoop over the
/// simulated drone (its sensor the FrameSource, its vehicle the CommandSink). The tracker is filled (for plotting
/// the observed area). `recorder`, when given, is sent every step too (a bag of the run). Error when the policy
/// rejects a frame.
/// checkpoints: when given, takes checkpoints and/or resumes from one; Error when the checkpoint to resume from
/// is of another world or config (CKPT-4) or its state is cut short or inconsistent (CKPT-1), or when a
/// checkpoint is asked of a stereo depth source (its state is not checkpointed).
Result<RunRecord> simulate(const sim::World& world, const sim::GroundTruth& gt, sim::CoverageTracker& tracker,
                           planner::ExplorationPolicy& policy, const RunConfig& cfg, const NodeCounts& counts,
                           const ProgressFn& progress = {}, harness::CommandSink* recorder = nullptr,
                           const Checkpointing* checkpoints = nullptr);

}  // namespace omnitopo::explore
