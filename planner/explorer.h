#pragma once
// The topological explorer (paper III-IV): per frame a descriptor; at the target frontier a visit that grows
// the graph; on the way node correction; global target selection; a Motion that flies the node path. A state
// machine (EXPL-8): its phases, transition and decisions are in planner/explorer_phases.h. Spec: EXPL-1 .. EXPL-8.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "omnitopo/core/topo_graph.h"
#include "omnitopo/planner/exploration_policy.h"
#include "omnitopo/planner/explorer_config.h"
#include "omnitopo/planner/explorer_phases.h"
#include "omnitopo/planner/explorer_stats.h"
#include "omnitopo/planner/motion.h"

namespace omnitopo::planner {

/// The topological exploration policy ("topo").
class Explorer : public ExplorationPolicy {
 public:
  /// limits: the vehicle's (one value for every part, EXPL-8); clock: monotonic seconds, used only to time the
  /// modules (never to decide anything). Error: the config is invalid (the field is named) or clock is empty
  /// ("explorer.clock").
  static Result<Explorer> create(const ExplorerConfig& cfg, const VehicleLimits& limits, std::function<double()> clock);

  Result<Step> step(const Frame& frame) override;
  std::string name() const override { return "topo"; }

  /// The topological graph grown so far.
  const TopoGraph& graph() const { return graph_; }
  /// Counts since create().
  const ExplorerStats& stats() const { return stats_; }
  /// The target frontier being flown to, if any.
  NodeId target() const { return target_; }
  /// The phase of the state machine (EXPL-8) after the last step().
  Phase phase() const { return phase_; }
  /// The trajectory commanded by the last step().
  const Trajectory& trajectory() const { return motion_->trajectory(); }
  /// The config in use, as given to create().
  const ExplorerConfig& config() const { return cfg_; }
  /// The vehicle's limits, as given to create().
  const VehicleLimits& limits() const { return limits_; }
  /// Everything a later step() reads, for a checkpoint (CKPT-3): the phase, target, counters, streaks, stats,
  /// the graph and the motion (its trajectory and local planner). The config is not written.
  void saveState(StateWriter& out) const;
  /// Replaces the state of this explorer (created with the config the saved one had) with saveState's bytes.
  /// Error naming the field when the bytes are cut short or inconsistent (a target that is not a live frontier);
  /// the explorer is then unchanged.
  Status loadState(StateReader& in);

 private:
  Explorer(const ExplorerConfig& cfg, const VehicleLimits& limits, TopoGraph graph, std::unique_ptr<Motion> motion,
           std::function<double()> clock);
  void fire(Event event);
  NodeId planningOrigin(const Descriptor& D, const Vec3& position) const;
  // OPEN-3: frontiers for the openings no waypoint saw, counted in the stats.
  void reopen();
  // Phase::Replan: the next target and the motion's plan to it, or Finished.
  void plan(const Frame& frame, const Descriptor& D, const Vec3& position, double t, Step& out);
  // Phase::Flying and Phase::BrakingToVisit: the visit, node correction and the attempt's checks.
  Status fly(const Frame& frame, const Descriptor& D, const BandDescriptor& band, double t, Step& out);
  /// This frame's descriptor in the body's height band blocked_height (the blocked check and node correction).
  Descriptor bandDescriptor(const Frame& frame) const;
  // The point the visit of the target is moved to (clearerVisitPoint, where the motion can rest, in the bounds).
  std::optional<Vec3> clearerPoint(const Descriptor& D, const Vec3& position) const;
  void stopToVisit(double t, Step& out);
  void failAttempt(NodeId target);
  void dropTarget();

  ExplorerConfig cfg_;
  VehicleLimits limits_;
  TopoGraph graph_;
  std::function<double()> clock_;
  std::unique_ptr<Motion> motion_;
  Phase phase_ = Phase::Start;
  NodeId current_;  // the last node the vehicle stood at (visited or passed)
  NodeId target_;
  Progress progress_;  // along the motion's path to the target
  std::map<NodeId, int> attempts_;
  EdgeSet blocked_edges_;  // edges found blocked in flight: later plans avoid them
  int invalid_streak_ = 0;
  int blocked_streak_ = 0;
  int visit_waits_ = 0;              // frames waited at the current target
  std::optional<Vec3> visit_point_;  // where the visit of target_ is made, once moved away from near returns
  double last_stamp_ = -1e300;
  ExplorerStats stats_;
  std::size_t last_descriptor_bytes_ = 0;
  // graph_.bytes() walks every node: recomputed only when graph_.revision() moved (not every frame).
  std::size_t graph_bytes_ = 0;
  std::uint64_t graph_bytes_revision_ = ~std::uint64_t{0};
};

}  // namespace omnitopo::planner
