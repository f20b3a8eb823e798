#pragma once
// The planner the ROS node drives, built from the node's parameters: the topological explorer with the run
// config's explorer settings (the same YAML `omnitopo explore --config` reads), the flight bounds and limits the
// parameters give. ROS-free and C++17-clean, so the node's ROS code (C++17) can include it.

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "omnitopo/core/result.h"
#include "omnitopo/harness/marker_scene.h"
#include "omnitopo/planner/exploration_policy.h"

namespace omnitopo::app_ros {

/// The planner's part of the node's parameters.
struct PlannerParams {
  std::string config_file;  ///< a run config YAML (its explorer sections are used); empty: the defaults
  std::optional<Vec3> bounds_min, bounds_max;  ///< the flight volume, world frame; both or neither
  std::optional<double> v_max, a_max;          ///< override the config's limits, m/s and m/s²
  std::optional<double> vehicle_radius;        ///< metres: the local planner's certificate
  std::optional<std::uint64_t> seed;           ///< the ATSP's seed
};

/// The planner and what the node shows of it.
struct NodePlanner {
  std::unique_ptr<planner::ExplorationPolicy> policy;
  std::function<void(nlohmann::json&)> status;  ///< adds the graph's counts and the planner's statistics
  harness::SceneFn scene;                       ///< adds the graph, the descriptor and the local grid
  double sensor_period_s = 0.1;                 ///< the run config's sensor period
};

/// Error naming the parameter or the config file's line.
Result<NodePlanner> makeNodePlanner(const PlannerParams& params);

}  // namespace omnitopo::app_ros
