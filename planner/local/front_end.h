#pragma once
// The local planner's front end (spec/local.md LOCAL-3): the global node path, joined from the vehicle's position,
// clipped to the horizon and the window; where a straight segment is blocked in the inflated grid, RRT-Connect
// (solvers/ompl_front) in the window finds the way around to the clipped end.

#include <optional>
#include <vector>

#include "omnitopo/core/result.h"
#include "omnitopo/planner/local/local_grid.h"
#include "omnitopo/solvers/ompl_front/rrt_connect.h"

namespace omnitopo::planner {

/// Front-end settings; validate() before use.
struct FrontEndConfig {
  double horizon_m = 2.5;       ///< the guide is cut after this much path length, metres
  double window_edge_m = 0.9;   ///< and where less than this is left ahead inside the window (room to brake from
                                ///< 1.8 m/s, along the direction of travel only), metres
  double margin_m = 0.05;       ///< free means clearance ≥ vehicle radius + margin_m, metres
  double escape_m = 0.3;        ///< a start free only without the margin is left straight, up to this far, metres
  double goal_shift_m = 0.25;   ///< an end at rest without goal_margin_m moves up to this far to one with it (or,
                                ///< when not free, to a free one), metres; less than the explorer's reach_radius
  double goal_margin_m = 0.15;  ///< the margin an end at rest wants (a visit there needs corridors of 0.25 m)
  /// RRT-Connect's settings, for the segments blocked in the inflated grid (its Error is named "front_end.rrt").
  ompl_front::RrtConfig rrt;
  /// Names the bad field.
  Status validate() const;
};

/// A collision-free polyline in the window from the vehicle to the clipped guide end.
struct FrontEndPath {
  std::vector<Vec3> points;        ///< ≥ 2 points, the first the vehicle's position
  bool reaches_guide_end = false;  ///< the last point is the guide's last point (not cut, not pulled back)
  bool cut = false;                ///< cut by the horizon or the window: its end has room to brake beyond it
  bool used_rrt = false;           ///< a blocked segment was replaced by an RRT-Connect path
  bool escaped = false;            ///< the start was free only without the margin: the first segment leads out
};

/// k + 1 for the segment k of path nearest p (the lowest k on ties); 0 for a path of one point.
std::size_t nodeAfterNearestLeg(const std::vector<Vec3>& path, const Vec3& p);

/// [start, guide[k+1], ..., guide.back()] where segment k of the guide is the one nearest start (a guide of one
/// point: [start, guide[0]]); repeated points dropped. Precondition: guide not empty.
std::vector<Vec3> joinGuide(const Vec3& start, const std::vector<Vec3>& guide);

/// The nearest point (half-cell steps up to cfg.escape_m, 16 level directions and straight up and down; the
/// one furthest towards `toward` on a ring) that is free with the margin and joined to start by a segment whose
/// clearanceBound is at least min(vehicle_radius, clearanceBound(start)) (never nearer an obstacle than start
/// when it is inside the inflated obstacle); nullopt when there is none or start is in an occupied cell's bound.
std::optional<Vec3> escapePoint(const LocalGrid& grid, const Vec3& start, const Vec3& toward,
                                const FrontEndConfig& cfg);

/// The path starts with a segment to escapePoint when start is free only without the margin. Error when start
/// is not free without the margin or has no escape, no point of the clipped guide is free, or RRT-Connect finds
/// no way.
Result<FrontEndPath> frontEndPath(const LocalGrid& grid, const Vec3& start, const std::vector<Vec3>& guide,
                                  const FrontEndConfig& cfg);

}  // namespace omnitopo::planner
