#pragma once
// The simulation loop: the sensor captures a frame at the vehicle's true pose, the policy plans, the vehicle
// follows the command, checked against ground truth at every physics step; coverage is scored from ground
// truth, never from the planner. A collision ends the run and is reported.

#include <functional>
#include <optional>
#include <vector>

#include "omnitopo/app/explore/run_config.h"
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
  std::vector<Vec3> flown;  ///< vehicle positions, one per frame
  DepthStats depth;         ///< what the stereo depth source did (zero for ray-cast depth)
};

/// Per-iteration graph counts a progress row needs (waypoints, frontiers) from the policy, if it has them.
using NodeCounts = std::function<std::pair<std::size_t, std::size_t>()>;
/// Called after each frame with the sim time and coverage (for a progress bar).
using ProgressFn = std::function<void(double sim_time_s, double coverage)>;

/// Runs `policy` in `world` until it finishes, collides or the time runs out: harness::runExplorationLoop over the
/// simulated drone (its sensor the FrameSource, its vehicle the CommandSink). The tracker is filled (for plotting
/// the observed area). `recorder`, when given, is sent every step too (a bag of the run). Error when the policy
/// rejects a frame.
Result<RunRecord> simulate(const sim::World& world, const sim::GroundTruth& gt, sim::CoverageTracker& tracker,
                           planner::ExplorationPolicy& policy, const RunConfig& cfg, const NodeCounts& counts,
                           const ProgressFn& progress = {}, harness::CommandSink* recorder = nullptr);

}  // namespace omnitopo::explore
