#pragma once
// The local planner (spec/local.md LOCAL-6, LOCAL-7; paper "Local Trajectory Planning"): per frame a local grid
// from that frame only, the front-end path along the global node path, a B-spline optimised by the chosen
// backend (NLopt or Ipopt), and a certificate checked on the resulting Trajectory before it is returned.
//
// How the explorer calls it (planner/explorer.cpp). Call it on EVERY frame while a target is being flown, not
// only when the target changes: each call re-checks the kept plan against the new frame (fast path, ~0.03 ms
// after the grid) and re-plans when it is blocked by new depth, when the guide's last point (the target)
// changes, or when less than keep_min_remaining_s of the optimised part is left (the periodic re-plan).
//
//   // member, once:  LocalPlanner lp_ = LocalPlanner::create(cfg.local, limits, clock_).value();  (a Result)
//   const double t = frame.stamp_s;
//   const VehicleState s{t, trajectory_.position(t), trajectory_.velocity(t), trajectory_.acceleration(t)};
//   std::vector<Vec3> guide;                        // node path to the target, world frame, ≥ 1 point
//   for (NodeId id : gp->path.nodes) guide.push_back(graph_.find(id)->position_W);
//   auto r = lp_.plan(frame, s, guide, /*is_final_target=*/true, /*bounds_W=*/std::nullopt);
//   if (!r.ok()) { ... }                            // bad input only (non-finite state or guide, bad pose)
//   trajectory_ = r.value().trajectory;             // passes through s at t: no jump (EXPL-4 holds)
//   step.timing.local_traj_ms = r.value().stats.total_ms;      // report timing_ms.local_traj
//   step.memory.local_grid = lp_.bytes();                      // report memory_bytes.local_grid
//   r.value().certificate  -> report.json trajectory block (max_speed, max_acc, min_clearance_m, ok)
//   r.value().stats        -> count failed (optimiser failures) and fallback != None (fallbacks flown)
//
// Two things in explorer.cpp read trajectory_.arcs() and will not see the optimised cubic pieces: the arrival
// times (arcs with a < 0) and blockedAhead() (the straight piece being flown). With this planner, arrival is the
// trajectory's end (it ends at rest at the target when it reaches it), and blocking is what the certificate
// checks on every frame. The segment follower stays selectable: keep calling Trajectory::restToRest instead.
//
// The returned trajectory ends at rest, so a caller that stops re-planning stops the vehicle. When
// stats.failed, the planner already fell back (stats.fallback):
//   Follower: brake to rest, then the straight-segment follower (Trajectory::restToRest) along the front-end
//             path at follower_speed_fraction * v_max, used only when it passes the certificate;
//   Escape:   the start is inside the inflated obstacle (0 < clearance bound < radius, depth noise near a
//             surface): brake, then straight out at the Follower's speed to the nearest point free with the
//             margin, never nearer an obstacle than the start; its certificate is reported as it is (not ok);
//   Stop:     brake to rest at a_max along the current velocity (hold when at rest); its certificate is
//             reported as it is (ok may be false: the start is inside an inflated obstacle, say) and the caller
//             should re-plan on the next frame (the explorer's attempt counting then applies).
// certificate.ok is true exactly when the returned trajectory passed the certificate.

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "omnitopo/planner/local/certificate.h"
#include "omnitopo/planner/local/front_end.h"
#include "omnitopo/planner/local/local_grid.h"
#include "omnitopo/planner/vehicle_limits.h"
#include "omnitopo/solvers/trajectory/optimiser.h"

namespace omnitopo::planner {

/// Everything the local planner needs besides the vehicle's limits; validate() before use. Defaults: NLopt.
struct LocalPlannerConfig {
  /// The per-frame grid: window, resolution, obstacle support (LOCAL-1).
  LocalGridConfig grid;
  /// How the node path becomes a collision-free polyline (LOCAL-3).
  FrontEndConfig front_end;
  /// Which solver optimises the B-spline.
  trajopt::Backend backend = trajopt::Backend::NLopt;
  /// The solver's iteration limit and tolerance.
  trajopt::OptimiserOptions optimiser;
  /// Weights of the optimiser's cost terms (finite, ≥ 0: "local_planner.weights").
  trajopt::Weights weights;
  double limit_fraction = 0.9;           ///< the optimiser's control polygon aims at this fraction of the limits
  double cruise_fraction = 0.8;          ///< the reference timing cruises at this fraction of v_max
  double knot_interval_s = 0.3;          ///< B-spline knot interval the timing aims at, seconds
  double clearance_safe_m = 0.45;        ///< soft clearance target of the optimiser, metres
  double clearance_hard_m = 0.3;         ///< hard clearance at the optimiser's samples, metres
  double field_margin_m = 0.6;           ///< the distance field covers the front-end path's box grown by this
  int attempts = 3;                      ///< optimisations per call, each with 1.5x more time than the last
  double follower_speed_fraction = 0.5;  ///< speed of the Follower fallback, fraction of v_max
  double sample_dt = 0.01;               ///< certificate sampling, seconds
  double keep_min_remaining_s = 1.0;     ///< fast path: keep the last plan while this much of it is left
  /// Names the bad field; the limits are the vehicle's (certified: v_max, a_max, and clearance ≥ radius).
  Status validate(const VehicleLimits& limits) const;
};

/// The state the new trajectory starts from (world frame).
struct VehicleState {
  double t = 0.0;         ///< seconds
  Vec3 p = Vec3::Zero();  ///< metres
  Vec3 v = Vec3::Zero();  ///< m/s
  Vec3 a = Vec3::Zero();  ///< m/s²
};

/// Which fallback was flown.
enum class Fallback {
  None,
  Follower,  ///< brake, then the straight-segment follower along the front-end path (certified)
  Stop,      ///< brake to rest (certificate as it is)
  Escape,    ///< start inside the inflated obstacle: brake, then straight out to escapePoint, never nearer an
             ///< obstacle than the start (certificate as it is: its clearance is the start's, below the radius)
};

/// Counts and times of one call.
struct LocalPlanStats {
  int optimiser_iterations = 0;  ///< summed over the attempts
  int attempts = 0;              ///< optimisations run
  double cost = 0.0;             ///< penalised cost of the last optimisation
  bool fast_path = false;        ///< the previous plan was still certified and kept
  bool used_rrt = false;         ///< the front end needed RRT-Connect
  bool failed = false;           ///< no optimised trajectory passed the certificate
  /// The fallback flown; None when an optimised (or the kept) trajectory passed the certificate.
  Fallback fallback = Fallback::None;
  double grid_ms = 0.0;   ///< LocalGrid::build (occupancy of this frame)
  double field_ms = 0.0;  ///< the distance field, computed only when the optimiser runs
  /// Milliseconds, in the order declared: the front end; the optimisations (summed over the attempts); the certificates
  /// (the kept plan's and every attempt's); the whole call, grid build included.
  ///@{
  double front_end_ms = 0.0, optimise_ms = 0.0, certify_ms = 0.0, total_ms = 0.0;
  ///@}
};

/// One call's answer.
struct LocalPlan {
  Trajectory trajectory = Trajectory::hold(Vec3::Zero(), 0.0);  ///< from the given state at its time
  Certificate certificate;                                      ///< of trajectory, from the given time on
  /// Counts and times of the call.
  LocalPlanStats stats;
  std::vector<Vec3> front_path;  ///< the front-end polyline (empty when it failed)
};

/// The local planner; holds its grid and the last certified plan between calls.
class LocalPlanner {
 public:
  /// limits: what every returned certificate checks; clock: monotonic seconds, used only to time the stages
  /// (never to decide anything).
  static Result<LocalPlanner> create(const LocalPlannerConfig& cfg, const VehicleLimits& limits,
                                     std::function<double()> clock);

  /// Plan from `state` along `guide_W` (the global node path, ≥ 1 point) using only `frame`'s points; ends at
  /// rest when the front-end path is not cut (FrontEndPath::cut) and is_final_target. bounds_W: the flight
  /// volume, if known. Error for bad input (non-finite state, empty or non-finite guide, bad pose, the body
  /// outside bounds_W: "local_grid.bounds"); otherwise a plan.
  Result<LocalPlan> plan(const Frame& frame, const VehicleState& state, const std::vector<Vec3>& guide_W,
                         bool is_final_target, const std::optional<Eigen::AlignedBox3d>& bounds_W = std::nullopt);

  /// The grid built from the last call's frame.
  const LocalGrid& grid() const { return grid_; }
  /// The configuration it was created with.
  const LocalPlannerConfig& config() const { return cfg_; }
  /// The vehicle's limits it was created with.
  const VehicleLimits& limits() const { return limits_; }
  /// Bytes held: the grid, the kept plan.
  std::size_t bytes() const;

  /// What it keeps between calls, for a checkpoint (CKPT-3): the last certified plan and what it was planned for.
  void saveState(StateWriter& out) const;
  /// Replaces it with saveState's bytes; faults are left in the reader.
  void loadState(StateReader& in);

 private:
  LocalPlanner(const LocalPlannerConfig& cfg, const VehicleLimits& limits, LocalGrid grid,
               std::function<double()> clock);
  // One optimisation of the front-end path; nullopt when the backend could not run.
  std::optional<Trajectory> optimise(const VehicleState& s, const std::vector<Vec3>& path, bool end_at_rest,
                                     double time_scale, LocalPlanStats& stats);
  // The certificate's limits: this planner's v_max, a_max and sample_dt.
  CertificateConfig certificateConfig() const;
  void fallBack(const VehicleState& s, const std::vector<Vec3>& path, LocalPlan& out) const;
  // The Escape fallback into out; false when there is no escape point or the motion to it is not acceptable.
  bool escape(const VehicleState& s, const std::vector<Vec3>& guide, LocalPlan& out) const;

  LocalPlannerConfig cfg_;
  VehicleLimits limits_;
  LocalGrid grid_;
  std::function<double()> clock_;
  std::unique_ptr<trajopt::TrajectoryOptimiser> optimiser_;
  std::optional<Trajectory> kept_;  // the last certified optimised plan
  Vec3 kept_goal_ = Vec3::Zero();   // the guide's last point it was planned for
  double kept_until_ = 0.0;         // when its optimised part ends (a braking tail may follow)
  bool kept_rest_ = false;          // it ends at rest where its front-end path ended (not cut)
};

}  // namespace omnitopo::planner
