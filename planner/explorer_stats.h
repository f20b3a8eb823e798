#pragma once
// The counts an exploration run's report prints (spec/planner.md EXPL-1 .. EXPL-8).

#include <cstddef>
#include <limits>

namespace omnitopo::planner {

/// Counts a report prints.
struct ExplorerStats {
  /// Frames accepted by step().
  std::size_t iterations = 0;
  /// Frontiers visited (turned into waypoints); the start is not counted.
  std::size_t visits = 0;
  std::size_t visit_waits = 0;  ///< frames a visit waited for a frame without a return inside the corridor
  std::size_t visit_steps = 0;  ///< visits moved away from returns nearer than visit_clearance
  /// Global plans made (new target choices), the first one included.
  std::size_t replans = 0;
  /// Global plans whose target came from the ATSP tour (GlobalPlan::used_atsp).
  std::size_t atsp_calls = 0;
  /// Targets node correction removed (correction_visits off, EXPL-2).
  std::size_t removed_by_correction = 0;
  std::size_t correction_visits = 0;  ///< Invalid targets visited where the vehicle came to rest
  /// Frontiers removed as unreachable: max_attempts failed, or cut off by blocked edges (EXPL-3).
  std::size_t unreachable_removed = 0;
  std::size_t opening_checks = 0;  ///< times no frontier was left and the openings were looked for (OPEN-3)
  std::size_t openings_found = 0;  ///< open borders with unseen probes those checks found
  std::size_t reopened = 0;        ///< frontiers made for them
  /// Times the follower's blocked-ahead check stopped the vehicle (blocked_visits included).
  std::size_t blocked_stops = 0;
  /// Graph edges found blocked in flight, never planned again (EXPL-3).
  std::size_t blocked_edges = 0;
  std::size_t blocked_visits = 0;       ///< blocks at the target: visited where the vehicle came to rest
  std::size_t brakes_to_visit = 0;      ///< straight brakes at a_max to visit where the vehicle rests (uncertified)
  std::size_t nodes_flown_through = 0;  ///< path nodes the follower did not stop at (EXPL-7)
  std::size_t local_plans = 0;          ///< local planner calls (optimised motion)
  std::size_t local_replans = 0;        ///< of which did not keep the last plan (re-planned, or fell back)
  std::size_t optimiser_failures = 0;   ///< calls where no optimised trajectory passed the certificate
  std::size_t fallback_follower = 0;    ///< of which flew the follower fallback
  std::size_t fallback_stop = 0;        ///< of which stopped
  std::size_t fallback_escape = 0;      ///< of which left the inflated obstacle the vehicle stood in
  std::size_t rrt_uses = 0;             ///< calls whose front end needed RRT-Connect
  double certified_max_speed = 0.0;     ///< largest speed over the passed certificates of the local plans, m/s
  /// Largest acceleration norm over the passed certificates of the local plans, m/s².
  double certified_max_acc = 0.0;
  /// Least clearance over the passed certificates of the local plans, metres (+inf before the first).
  double certified_min_clearance_m = std::numeric_limits<double>::infinity();
};

}  // namespace omnitopo::planner
