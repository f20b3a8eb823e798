#pragma once
// What the topological explorer is configured by (spec/planner.md EXPL-1 .. EXPL-8). The vehicle's limits are not
// here: they are one VehicleLimits value passed beside this config.

#include "omnitopo/core/topo_graph.h"
#include "omnitopo/planner/global_planner.h"
#include "omnitopo/planner/local/local_planner.h"
#include "omnitopo/planner/vehicle_limits.h"

namespace omnitopo::planner {

/// How the vehicle is moved along the node path.
enum class LocalMotion {
  Optimised,  ///< the local planner (planner/local): grid from each frame, front end, optimised B-spline, certified
  Follower,   ///< the reference: rest-to-rest straight segments through the path's nodes
};

/// Everything the explorer needs besides the vehicle's limits; validate() before use.
struct ExplorerConfig {
  /// The topological graph's config (descriptor, frontiers, sight lines, spacing, flight bounds).
  GraphConfig graph;
  /// Target selection (PLAN-2).
  GlobalPlannerConfig global;
  double reach_radius = 0.3;         ///< a target this near (horizontally) is visited, metres
  double correction_range = 5.0;     ///< node correction judges targets nearer than this, metres (braking from
                                     ///< 2 m/s at 2 m/s² takes 1 m: judge early)
  int correction_confirmations = 2;  ///< consecutive Invalid verdicts before node correction acts on a target
  /// Instead of removed, an Invalid target is visited where the vehicle comes to rest (false: the paper's removal).
  bool correction_visits = true;
  /// An obstacle this near on the way ahead stops the follower, metres; the check's corridor is the vehicle's
  /// radius.
  double blocked_lookahead = 2.0;
  double blocked_height = 0.4;    ///< height band of that check, metres (the body's 0.3 m and a margin)
  int blocked_confirmations = 2;  ///< consecutive blocked frames before the vehicle stops and re-plans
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
  /// has most sight corridors of its visit blocked, and its frontiers are lost.
  double visit_clearance = 0.5;
  /// The follower flies straight through a waypoint whose descriptor saw the line past it free, and stops only
  /// where it did not (EXPL-7; false: at every node of the path). Stopping at each node of a straight tunnel
  /// made half the follower's flight time acceleration and braking.
  bool fly_through_nodes = true;
  LocalMotion local_motion = LocalMotion::Optimised;  ///< the certified local planner; Follower: the reference
  LocalPlannerConfig local;                           ///< the optimised motion's local planner

  /// The paper read literally (GraphConfig::paperLiteral, no blocked check).
  static ExplorerConfig paperLiteral();
  /// Names the bad field; limits: the vehicle's (the blocked check's corridor is its radius).
  Status validate(const VehicleLimits& limits) const;
};

}  // namespace omnitopo::planner
