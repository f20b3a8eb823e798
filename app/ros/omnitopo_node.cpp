// omnitopo_node: the ROS1 node. Odometry and clouds in, setpoints (quadrotor_msgs/PositionCommand,
// mavros_msgs/PositionTarget), the trajectory, markers and a status topic out; the exploration loop is
// harness::runExplorationLoop over the ROS edge, the same loop the simulator runs.
#include <cstdio>
#include <cstring>
#include <exception>

#include <ros/ros.h>

#include "omnitopo/app/ros/node_params.h"
#include "omnitopo/app/ros/node_planner.h"
#include "omnitopo/harness/ros/ros_edge.h"

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0) {
      std::printf("omnitopo_node: parameters (private namespace)\n%s", omnitopo::app_ros::describeNodeParams().c_str());
      return 0;
    }
  ros::init(argc, argv, "omnitopo_node");
  ros::NodeHandle nh, pnh("~");
  std::vector<std::string> unknown;
  auto params = omnitopo::app_ros::readNodeParams(pnh, unknown);
  for (const std::string& u : unknown) ROS_WARN("omnitopo: unknown parameter %s (ignored)", u.c_str());
  if (!params.ok()) {
    ROS_FATAL("omnitopo: %s", params.error().describe().c_str());
    return 1;
  }
  auto planner = omnitopo::app_ros::makeNodePlanner(params.value().planner);
  if (!planner.ok()) {
    ROS_FATAL("omnitopo: %s", planner.error().describe().c_str());
    return 1;
  }
  omnitopo::harness::ros1::RosEdge edge(nh, pnh, params.value().edge, planner.value().status, planner.value().scene);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ROS_INFO("omnitopo: waiting for odometry on %s and clouds on %s", params.value().edge.odom_topic.c_str(),
           params.value().edge.cloud_topic.c_str());
  try {
    auto loop = omnitopo::harness::runExplorationLoop(edge, *planner.value().policy, edge);
    if (!loop.ok()) edge.plannerFailed(loop.error().describe());
  } catch (const std::exception& e) {
    // An allocation failure, or a contract failing outside the policy's step in a flight build (inside it, the
    // loop returns the violation as an Error, HARN-4).
    edge.plannerFailed(e.what());
  }
  // The setpoint timer goes on (a hold) until the node is shut down.
  ros::waitForShutdown();
  edge.shutdown();
  return 0;
}
