#pragma once
// The dense-grid baseline ("dense"), a classic frontier explorer in FUEL's style behind the same
// ExplorationPolicy as the topological explorer: every frame is fused into a global occupancy grid and the
// frontier cells are updated in the changed box (map update); when a plan is needed, frontier clusters, one
// viewpoint each, an open ATSP tour over the viewpoints with grid shortest-path costs (global path); then a
// trajectory along the shortcut grid path (local trajectory). It re-plans on arrival, when the target cluster has
// mostly been seen on the way, and when the path ahead is blocked.
//
// A cluster it cannot explore now (no viewpoint, not cleared on arrival, or unreachable for stranded_plans plans in
// a row) is made dormant; when no other cluster is left, every dormant cell is woken for another pass, provided
// the map has grown by wake_min_new_m3 since the last pass. It finishes only when that pass is refused.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "omnitopo/baselines/dense/frame_fusion.h"
#include "omnitopo/baselines/dense/frontier_map.h"
#include "omnitopo/baselines/dense/nav_slice.h"
#include "omnitopo/baselines/dense/viewpoint.h"
#include "omnitopo/planner/exploration_policy.h"
#include "omnitopo/planner/vehicle_limits.h"

namespace omnitopo::dense {

/// Everything the baseline is tuned by; validate() before use.
struct DenseConfig {
  GridConfig grid;
  ClusterConfig cluster;
  ViewpointConfig viewpoint;
  double safety_margin = 0.1;        ///< metres added to the vehicle radius for where it may fly
  double covered_fraction = 0.25;    ///< re-plan when fewer than this fraction of the target's cells are frontier
  int blocked_confirmations = 2;     ///< consecutive frames with the path ahead blocked before it brakes and re-plans
  double blocked_lookahead_s = 2.0;  ///< how much of the trajectory ahead is checked, seconds
  std::uint64_t atsp_node_limit = 1'000;  ///< as the topological planner's
  /// The tour covers at most this many viewpoints, the nearest by path length (bounds the cost matrix in large
  /// maps; it can only make the baseline faster than a tour over all).
  std::size_t atsp_max_viewpoints = 30;
  /// Plans in a row with no viewpoint reachable before the unreachable clusters are made dormant (the vehicle holds
  /// meanwhile; a start column hemmed in by noise usually frees itself within a few frames).
  int stranded_plans = 10;
  /// When no traversable column lies within 0.5 m of the vehicle (fresh depth has closed its own), a plan starts
  /// from the nearest one within this radius that a straight line at the flight height reaches without meeting a
  /// cell that may be occupied, metres.
  double retreat_radius_m = 2.0;
  /// Volume the map must have observed since the last pass over the dormant clusters before another, m³.
  double wake_min_new_m3 = 2.0;
  std::uint64_t seed = 1;  ///< ATSP local search
  Status validate() const;
};

/// Counts a report prints.
struct DenseStats {
  std::size_t iterations = 0;
  std::size_t plans = 0;
  std::size_t atsp_calls = 0;
  std::size_t arrivals = 0;
  std::size_t covered_replans = 0;
  std::size_t blocked_stops = 0;
  std::size_t dormant_clusters = 0;  ///< clusters made dormant, the sum of the three below
  std::size_t dormant_no_viewpoint = 0;
  std::size_t dormant_unreachable = 0;
  std::size_t dormant_not_cleared = 0;  ///< arrivals that left at least covered_fraction of the target frontier
  std::size_t stranded_plans = 0;       ///< plans that found clusters but no reachable viewpoint
  std::size_t wakes = 0;                ///< passes over the dormant clusters
  std::size_t woken_cells = 0;          ///< dormant cells those passes woke
  std::size_t dormant_cells_left = 0;   ///< dormant frontier cells when it finished
  std::size_t last_clusters = 0;        ///< clusters at the last plan
  std::size_t no_start = 0;             ///< plans skipped: no traversable column near the vehicle
  std::size_t retreats = 0;             ///< plans that started from a column beyond 0.5 m (retreat_radius_m)
};

/// The policy.
class DenseExplorer : public planner::ExplorationPolicy {
 public:
  /// bounds: the exploration box the grid covers; clock: monotonic seconds, for the timings only.
  static Result<DenseExplorer> create(const DenseConfig& cfg, const Box& bounds, const SensorLayout& sensor,
                                      const planner::VehicleLimits& vehicle, std::function<double()> clock);

  Result<planner::Step> step(const Frame& frame) override;
  std::string name() const override { return "dense"; }

  const OccupancyGrid& grid() const { return grid_; }
  const FrontierMap& frontiers() const { return frontiers_; }
  const DenseStats& stats() const { return stats_; }
  /// Viewpoints flown to, in order (for the map figure).
  const std::vector<Vec3>& targets() const { return targets_; }

 private:
  DenseExplorer(const DenseConfig& cfg, OccupancyGrid grid, const SensorLayout& sensor,
                const planner::VehicleLimits& vehicle, std::function<double()> clock);
  void plan(const Vec3& position, double t, planner::Step& out);
  bool targetCovered() const;
  /// Wakes the dormant cells for another pass if the map has grown enough since the last; false if refused.
  bool wakeDormant();
  bool blockedAhead(const Vec3& position, double t) const;
  /// The local planner: the reference follower (rest-to-rest through the shortcut path's corners, as the
  /// topological explorer flies). The optimised local planner of issue 5 is to be chosen here.
  Result<planner::Trajectory> localTrajectory(const std::vector<Vec3>& corners, double t0) const;
  std::vector<Vec3> shortcut(const Vec3& from, const std::vector<Column>& path) const;

  DenseConfig cfg_;
  SensorLayout sensor_;
  planner::VehicleLimits vehicle_;  // the same vehicle as the topological explorer's
  std::function<double()> clock_;
  OccupancyGrid grid_;
  FrontierMap frontiers_;
  FrameFusion fusion_;
  std::optional<NavSlice> slice_;  // at the first frame's height
  planner::Trajectory trajectory_ = planner::Trajectory::hold(Vec3::Zero(), 0.0);
  bool has_target_ = false;
  std::vector<std::uint32_t> target_cells_;
  std::vector<Vec3> targets_;
  int blocked_streak_ = 0;
  int stranded_streak_ = 0;
  std::optional<std::size_t> observed_at_wake_;  // the grid's observed cells at the last pass
  double last_stamp_ = -1e300;
  bool finished_ = false;
  DenseStats stats_;
};

}  // namespace omnitopo::dense
