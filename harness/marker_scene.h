#pragma once
// What a viewer draws of a planning iteration, as plain geometry (world frame): the graph (waypoints, edges), the
// frontiers, the descriptor fan, the local grid's window with the cells the frame's points fill in it, and the
// trajectory. The ROS adapter turns it into a visualization_msgs/MarkerArray; no ROS here.

#include <functional>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "omnitopo/core/frame.h"
#include "omnitopo/planner/trajectory.h"

namespace omnitopo {
class TopoGraph;
class Descriptor;
namespace planner {
struct LocalGridConfig;
}
}  // namespace omnitopo

namespace omnitopo::harness {

/// One iteration's geometry, world frame; empty parts are left out.
struct MarkerScene {
  double stamp_s = 0.0;  ///< node time
  std::vector<Vec3> waypoints, frontiers;
  std::vector<std::pair<Vec3, Vec3>> edges;
  Vec3 vehicle_W = Vec3::Zero();
  std::vector<Vec3> fan_ends;       ///< one per descriptor sector, at its range along the sector's middle bearing
  Eigen::AlignedBox3d grid_window;  ///< empty: no local grid
  std::vector<Vec3> grid_cells;     ///< centres of the cells the frame's points fall in inside the window
  double grid_resolution = 0.1;
  std::vector<Vec3> trajectory;  ///< sampled every 0.05 s from the frame's time to its end
};

/// The planner's parts of a scene for a frame (the graph, the descriptor, the local grid), filled by whoever holds
/// the planner.
using SceneFn = std::function<void(const Frame&, MarkerScene&)>;

/// The scene's vehicle, trajectory and stamp (node time = planner time + planner_to_node_s).
MarkerScene baseScene(const Frame& frame, const planner::Trajectory& trajectory, double planner_to_node_s);
/// Adds the graph's waypoints, frontiers and edges.
void addGraph(MarkerScene& scene, const TopoGraph& graph);
/// Adds the descriptor's fan around the vehicle (sector 0 starts at bearing 0, world axes).
void addFan(MarkerScene& scene, const Descriptor& descriptor);
/// Adds the local planner's window around the frame's body and the cells its points fall in.
void addLocalGrid(MarkerScene& scene, const planner::LocalGridConfig& cfg, const Frame& frame);

}  // namespace omnitopo::harness
