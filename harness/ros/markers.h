#pragma once
// A MarkerScene as one visualization_msgs/MarkerArray; namespaces name the parts (graph_waypoints, graph_edges,
// frontiers, descriptor_fan, local_grid_window, local_grid_cells, trajectory), so a viewer can toggle each.

#include <string>

#include <visualization_msgs/MarkerArray.h>

#include "omnitopo/harness/marker_scene.h"
#include "omnitopo/harness/ros/conversions.h"

namespace omnitopo::harness::ros1 {

/// The marker array of a scene, stamped at its time, in frame_id.
visualization_msgs::MarkerArray markersOf(const MarkerScene& scene, const TimeBase& time, const std::string& frame_id);

}  // namespace omnitopo::harness::ros1
