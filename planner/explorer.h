#pragma once
// The topological explorer (paper III-IV): per frame a descriptor; at the target frontier a visit that grows
// the graph; on the way node correction; global target selection; a rest-to-rest trajectory along the node
// path. Spec: EXPL-1 .. EXPL-7.

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "core/topo_graph.h"
#include "planner/exploration_policy.h"
#include "planner/global_planner.h"
#include "planner/local/local_planner.h"

namespace omnitopo::planner {

/// How the vehicle is moved along the node path.
enum class LocalMotion {
  Optimised,  ///< the local planner (planner/local): grid from each frame, front end, optimised B-spline, certified
  Follower,   ///< the reference: rest-to-rest straight segments through the path's nodes
};

/// Everything the explorer needs; validate() before use.
struct ExplorerConfig {
  GraphConfig graph;
  GlobalPlannerConfig global;
  double v_max = 2.0;                ///< m/s
  double a_max = 2.0;                ///< m/s²
  double reach_radius = 0.3;         ///< a target this near (horizontally) is visited, metres
  double correction_range = 5.0;     ///< node correction judges targets nearer than this, metres (braking from
                                     ///< 2 m/s at 2 m/s² takes 1 m: judge early)
  int correction_confirmations = 2;  ///< consecutive Invalid verdicts before node correction acts on a target
  /// Instead of removed, an Invalid target is visited where the vehicle comes to rest (false: the paper's removal).
  bool correction_visits = true;
  double blocked_lookahead = 2.0;    ///< an obstacle this near on the way ahead stops the vehicle, metres
  double blocked_half_width = 0.15;  ///< corridor for that check, metres (the vehicle's radius)
  double blocked_height = 0.4;       ///< height band of that check, metres (the body's 0.3 m and a margin)
  int blocked_confirmations = 2;     ///< consecutive blocked frames before the vehicle stops and re-plans
  /// On the final leg, a block no further than this short of the target (metres along the leg; the target sits
  /// at a corner the leg grazes) is no failed attempt: the vehicle brakes and visits where it comes to rest
  /// (0: every block is a failed attempt). Blocking the leg cut off a frontier's only edge for good.
  double blocked_visit_margin = 0.5;
  int max_attempts = 3;             ///< a target not reached after this many attempts is removed
  double attempt_grace_s = 3.0;     ///< an attempt fails when the trajectory ended this long ago, seconds
  double progress_timeout_s = 6.0;  ///< or when the vehicle came no nearer to its target for this long, seconds
  /// At its target, at rest, the vehicle does not visit from a frame with a return nearer than the sight
  /// corridor's half-width (an outlier pair there blocks every sight line of the visit); it waits up to this many
  /// frames for one without (0: visit at once).
  int visit_wait_frames = 3;
  /// At its target, at rest, a frame with returns nearer than this (metres) moves the visit once: the vehicle
  /// steps away from them by the shortfall of the nearest and visits there (0: never). A waypoint beside a wall
  /// has most sight corridors of its visit blocked, and its frontiers are lost (tunnel seed 3, darpa_tunnel seed 3).
  double visit_clearance = 0.5;
  /// The follower flies straight through a waypoint whose descriptor saw the line past it free, and stops only
  /// where it did not (EXPL-7; false: at every node of the path). Stopping at each node of a straight tunnel
  /// made half the follower's flight time acceleration and braking.
  bool fly_through_nodes = true;
  LocalMotion local_motion = LocalMotion::Optimised;  ///< the certified local planner; Follower: the reference
  LocalPlannerConfig local;  ///< its v_max and a_max are this config's (set by Explorer::create)

  /// The paper read literally (GraphConfig::paperLiteral, no blocked check).
  static ExplorerConfig paperLiteral();
  Status validate() const;
};

/// Counts a report prints.
struct ExplorerStats {
  std::size_t iterations = 0;
  std::size_t visits = 0;
  std::size_t visit_waits = 0;  ///< frames a visit waited for a frame without a return inside the corridor
  std::size_t visit_steps = 0;  ///< visits moved away from returns nearer than visit_clearance
  std::size_t replans = 0;
  std::size_t atsp_calls = 0;
  std::size_t removed_by_correction = 0;
  std::size_t correction_visits = 0;  ///< Invalid targets visited where the vehicle came to rest
  std::size_t unreachable_removed = 0;
  std::size_t blocked_stops = 0;
  std::size_t blocked_edges = 0;
  std::size_t blocked_visits = 0;       ///< blocks at the target: visited where the vehicle came to rest
  std::size_t nodes_flown_through = 0;  ///< path nodes the follower did not stop at (EXPL-7)
  std::size_t local_plans = 0;          ///< local planner calls (optimised motion)
  std::size_t local_replans = 0;        ///< of which optimised anew (not the kept plan)
  std::size_t optimiser_failures = 0;   ///< calls where no optimised trajectory passed the certificate
  std::size_t fallback_follower = 0;    ///< of which flew the follower fallback
  std::size_t fallback_stop = 0;        ///< of which stopped
  std::size_t fallback_escape = 0;      ///< of which left the inflated obstacle the vehicle stood in
  std::size_t rrt_uses = 0;             ///< calls whose front end needed RRT-Connect
  double certified_max_speed = 0.0;     ///< over the certificates of the trajectories flown
  double certified_max_acc = 0.0;
  double certified_min_clearance_m = std::numeric_limits<double>::infinity();
};

/// The topological exploration policy ("topo").
class Explorer : public ExplorationPolicy {
 public:
  /// clock: monotonic seconds, used only to time the modules (never to decide anything).
  static Result<Explorer> create(const ExplorerConfig& cfg, std::function<double()> clock);

  Result<Step> step(const Frame& frame) override;
  std::string name() const override { return "topo"; }

  const TopoGraph& graph() const { return graph_; }
  const ExplorerStats& stats() const { return stats_; }
  /// The target frontier being flown to, if any.
  NodeId target() const { return target_; }
  const Trajectory& trajectory() const { return trajectory_; }
  const ExplorerConfig& config() const { return cfg_; }

 private:
  Explorer(const ExplorerConfig& cfg, TopoGraph graph, std::optional<LocalPlanner> local,
           std::function<double()> clock);
  NodeId lastPassedWaypoint(double t) const;
  NodeId planningOrigin(const Descriptor& D, const Vec3& position) const;
  void plan(const Frame& frame, const Descriptor& D, const Vec3& position, double t, Step& out);
  void planLocal(const Frame& frame, double t, Step& out);
  // p_W moved into the part of the flight bounds the local planner's window can use (optimised motion).
  Vec3 reachableByLocal(const Vec3& p_W) const;
  bool onFinalLeg(double t) const;
  /// This frame's descriptor in the body's height band blocked_height (the blocked check and node correction).
  Descriptor bandDescriptor(const Frame& frame) const;
  /// When the way ahead is blocked: how far along it the body's corridor stays clear (metres); else nullopt.
  /// band: this frame's bandDescriptor, made here if the check needs it and it is not made yet.
  std::optional<double> blockedAhead(const Frame& frame, std::optional<Descriptor>& band, const Vec3& position,
                                     double t) const;
  /// Where a visit from `position` with descriptor D should be made instead, when returns nearer than
  /// visit_clearance push it away (their shortfalls summed as vectors); nullopt when they do not or cancel out.
  std::optional<Vec3> clearerVisitPoint(const Descriptor& D, const Vec3& position) const;
  /// A fresh single-leg flight from rest to p (the visit point of the current target).
  void flyTo(const Frame& frame, const Vec3& p, double t, Step& out);
  /// Brakes now and visits the target wherever the vehicle comes to rest (a block at it, or node correction).
  void stopToVisit(double t, Step& out);
  void failAttempt(NodeId target);
  void avoidLegAt(double t);
  void dropTarget();

  ExplorerConfig cfg_;
  TopoGraph graph_;
  std::function<double()> clock_;
  std::optional<LocalPlanner> local_;  // set for optimised motion
  std::vector<Vec3> guide_;            // the node path to the target, world frame (optimised motion)
  std::size_t guide_next_ = 0;         // the guide node the vehicle flies to next (passNodes; optimised motion)
  std::vector<Vec3> local_guide_;      // what the local planner is given: the vehicle, then guide_[guide_next_..]
  double progress_best_ = 0.0;         // least distance to the target since it was chosen
  double progress_time_ = 0.0;         // when it last shrank by progress_step
  NodeId current_;                     // the last node the vehicle stood at (visited or passed)
  NodeId target_;
  Trajectory trajectory_ = Trajectory::hold(Vec3::Zero(), 0.0);
  std::vector<std::pair<double, NodeId>> arrivals_;  // when the trajectory comes to rest at each path node
  std::map<NodeId, int> attempts_;
  EdgeSet blocked_edges_;  // edges found blocked in flight: later plans avoid them
  NodeId plan_origin_;     // the node the current plan starts on (invalid: between nodes)
  int invalid_streak_ = 0;
  int blocked_streak_ = 0;
  int visit_waits_ = 0;              // frames waited at the current target
  bool visit_at_rest_ = false;       // stopToVisit: visit wherever the vehicle comes to rest
  std::optional<Vec3> visit_point_;  // where the visit of target_ is made, once moved away from near returns
  double last_stamp_ = -1e300;
  double plan_start_ = -1e300;  // when the current plan's own pieces start (after braking)
  bool finished_ = false;
  ExplorerStats stats_;
  std::size_t last_descriptor_bytes_ = 0;
  // graph_.bytes() walks every node: recomputed only when graph_.revision() moved (not every frame).
  std::size_t graph_bytes_ = 0;
  std::uint64_t graph_bytes_revision_ = ~std::uint64_t{0};
};

}  // namespace omnitopo::planner
