#pragma once
// The node's ROS parameters (private namespace) as the harness's and the planner's config structs: the one place
// where parameter names meet the code. Each parameter is declared once (name, doc, where it goes); unknown
// parameters are warned about by name; a bad value is an Error naming the parameter.

#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "omnitopo/app/ros/node_planner.h"
#include "omnitopo/harness/edge_config.h"

namespace omnitopo::app_ros {

/// Everything the node is configured by.
struct NodeParams {
  harness::EdgeConfig edge;
  PlannerParams planner;
};

/// Reads and validates the parameters under pnh's namespace; `unknown` receives the names no declaration has.
Result<NodeParams> readNodeParams(const ros::NodeHandle& pnh, std::vector<std::string>& unknown);
/// "name: doc" of every parameter, one a line (the node's --help and the README).
std::string describeNodeParams();

}  // namespace omnitopo::app_ros
