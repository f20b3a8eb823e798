#pragma once
// How the explorer moves the vehicle along a node path (spec/planner.md EXPL-6, EXPL-7, EXPL-8): one interface
// with two motions behind it, the certified optimised local planner (OptimisedMotion) and the reference
// rest-to-rest follower (FollowerMotion). The explorer decides where to go and when; a Motion decides how, holds
// the trajectory being flown and knows how far along its path the vehicle is.

#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "omnitopo/core/topo_graph.h"
#include "omnitopo/planner/exploration_policy.h"
#include "omnitopo/planner/explorer_config.h"
#include "omnitopo/planner/explorer_stats.h"
#include "omnitopo/planner/graph_search.h"
#include "omnitopo/planner/trajectory.h"
#include "omnitopo/planner/vehicle_limits.h"

namespace omnitopo::planner {

/// This frame's descriptor in the body's height band (made on first use, then kept for the frame).
using BandDescriptor = std::function<const Descriptor&()>;

/// A way of flying the explorer's plans.
class Motion {
 public:
  virtual ~Motion() = default;
  Motion(const Motion&) = delete;
  Motion& operator=(const Motion&) = delete;

  /// The trajectory being flown (world frame).
  const Trajectory& trajectory() const { return trajectory_; }
  /// A new plan along `path` (graph nodes from the planning origin to `target`, ≥ 1) from the state the current
  /// trajectory commands at t (EXPL-4: no jump); the frame's position is the vehicle's when it is at rest.
  virtual void follow(const Frame& frame, const TopoGraph& graph, const std::vector<NodeId>& path,
                      const EdgeSet& blocked, NodeId target, double t, Step& out, ExplorerStats& stats) = 0;
  /// A fresh leg from rest at the frame's position to p (where the visit of `target` was moved).
  virtual void flyTo(const Frame& frame, const Vec3& p, NodeId target, double t, Step& out, ExplorerStats& stats) = 0;
  /// Each frame of a flight: moves on along the path past the nodes the vehicle passed; the waypoint of the path
  /// it passed last when the motion knows one (invalid otherwise).
  virtual NodeId advance(const TopoGraph& graph, const Vec3& position, double t) = 0;
  /// The vehicle flies the path's last leg, to the target itself.
  virtual bool onFinalLeg(double t) const = 0;
  /// Metres left along the path from `position`.
  virtual double remaining(const Vec3& position) const = 0;
  /// When the way ahead is blocked in the body's band: how far the body's corridor stays clear, metres; nullopt
  /// when it is clear or the motion has no such check (the optimised motion's certificate judges every frame).
  virtual std::optional<double> blockedAhead(const BandDescriptor& band, const TopoGraph& graph, const Vec3& position,
                                             double t) const = 0;
  /// The path's leg (its two end nodes) flown at time t, when the motion knows it.
  virtual std::optional<std::pair<NodeId, NodeId>> legAt(double t) const = 0;
  /// Each frame of a flight after the explorer's checks: the optimised motion re-plans against the frame's depth.
  virtual void refine(const Frame& frame, double t, Step& out, ExplorerStats& stats) = 0;
  /// The point nearest p_W where this motion can come to rest (the flight bounds shrunk by what its planner needs).
  virtual Vec3 reachable(const Vec3& p_W) const = 0;
  /// Bytes held: the trajectory, the path, the local planner's grid.
  virtual std::size_t bytes() const = 0;
  /// Its state for a checkpoint (CKPT-3): the trajectory, then what the motion keeps between frames.
  virtual void saveState(StateWriter& out) const;
  /// Replaces its state with saveState's bytes (a motion made from the same config); faults are left in the reader.
  virtual void loadState(StateReader& in);

  /// Brakes at a_max from the state at t along the direction of motion (EXPL-4).
  void brake(double t);
  /// Comes to rest and holds: braking when moving at t, else holding at `position`.
  void halt(const Vec3& position, double t);

 protected:
  /// limits: the vehicle's; clock: monotonic seconds, used only to time the modules.
  Motion(const VehicleLimits& limits, std::function<double()> clock);
  VehicleLimits limits_;           ///< the vehicle's limits
  std::function<double()> clock_;  ///< monotonic seconds: times the modules, never decides anything
  /// The trajectory being flown (world frame); a hold at the origin before the first plan.
  Trajectory trajectory_ = Trajectory::hold(Vec3::Zero(), 0.0);
};

/// The motion cfg.local_motion names; Error when its planner cannot be made from cfg.
Result<std::unique_ptr<Motion>> makeMotion(const ExplorerConfig& cfg, const VehicleLimits& limits,
                                           std::function<double()> clock);

}  // namespace omnitopo::planner
