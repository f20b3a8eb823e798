#pragma once
// Where the reference follower comes to rest along a node path (spec/planner.md EXPL-7): it flies straight
// past a waypoint when the waypoints of that stretch of the path saw the straight line free, so it stops only
// where the path turns out of what they saw.

#include <cstddef>
#include <vector>

#include "omnitopo/core/topo_graph.h"
#include "omnitopo/planner/graph_search.h"

namespace omnitopo::planner {

/// The indices of points (a path from points[0], the vehicle's start, through nodes[k] at points[k]) that the
/// follower stops at: 0, the last and every point it cannot fly through. Point j (0 < j < last) is flown
/// through when nodes[j] is a waypoint, the line from the last stop to points[j + 1] is not in `blocked` (a leg
/// found blocked in flight is flown along its nodes next time), and every sample of that line, at most step_m
/// apart, is seen free by one of the waypoints among the nodes from the last stop to j + 1: its descriptor sees
/// a clear corridor (the graph's visibility config) to the sample extended by the corridor's half-width away
/// from the waypoint. Each waypoint's descriptor is unpacked once. nodes[0] may be invalid (the start is no
/// node). step_m > 0, points.size() == nodes.size() ≥ 1.
std::vector<std::size_t> flownStops(const TopoGraph& graph, const std::vector<Vec3>& points,
                                    const std::vector<NodeId>& nodes, const EdgeSet& blocked, double step_m);

}  // namespace omnitopo::planner
