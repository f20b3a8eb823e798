// Uses omnitopo as a library: a descriptor and a topological graph from one point cloud, then one step of
// the explorer on the same frame. Prints what it found and exits 0 when every step worked.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "omnitopo/core/descriptor.h"
#include "omnitopo/core/topo_graph.h"
#include "omnitopo/planner/explorer.h"

namespace {

// A 10 x 6 m room around the body with a 1.2 m gap in its east wall: points every 5 cm, body frame.
std::vector<omnitopo::Point3f> roomWithADoor() {
  std::vector<omnitopo::Point3f> points;
  for (double z = -0.25; z <= 0.25; z += 0.25) {
    for (double x = -5.0; x <= 5.0; x += 0.05) {
      points.emplace_back(static_cast<float>(x), 3.0f, static_cast<float>(z));
      points.emplace_back(static_cast<float>(x), -3.0f, static_cast<float>(z));
    }
    for (double y = -3.0; y <= 3.0; y += 0.05) {
      points.emplace_back(-5.0f, static_cast<float>(y), static_cast<float>(z));
      if (std::abs(y) > 0.6) points.emplace_back(5.0f, static_cast<float>(y), static_cast<float>(z));
    }
  }
  return points;
}

double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main() {
  omnitopo::Frame frame;
  frame.stamp_s = 0.0;
  frame.T_W_B.translation() = omnitopo::Vec3(0.0, 0.0, 1.0);
  frame.points_B = roomWithADoor();

  const omnitopo::planner::ExplorerConfig cfg;
  auto described = omnitopo::makeDescriptor(frame.points_B, frame.T_W_B.linear(), cfg.graph.descriptor);
  if (!described.ok()) {
    std::fprintf(stderr, "descriptor: %s\n", described.error().describe().c_str());
    return 1;
  }
  const omnitopo::Descriptor& D = described.value().descriptor;
  std::printf("descriptor: %d sectors, %zu points binned\n", D.size(), described.value().stats.binned);

  auto graph = omnitopo::TopoGraph::create(cfg.graph);
  if (!graph.ok()) return 1;
  auto start = graph.value().addStart(frame.T_W_B.translation(), D);
  if (!start.ok()) {
    std::fprintf(stderr, "graph: %s\n", start.error().describe().c_str());
    return 1;
  }
  std::printf("graph: %zu frontier(s) from the start waypoint\n", start.value().added.size());

  const omnitopo::planner::VehicleLimits limits;  // the paper's 2 m/s, 2 m/s², a 0.15 m body
  auto explorer = omnitopo::planner::Explorer::create(cfg, limits, monotonicSeconds);
  if (!explorer.ok()) {
    std::fprintf(stderr, "explorer: %s\n", explorer.error().describe().c_str());
    return 1;
  }
  auto step = explorer.value().step(frame);
  if (!step.ok()) {
    std::fprintf(stderr, "step: %s\n", step.error().describe().c_str());
    return 1;
  }
  const omnitopo::Vec3 p = step.value().command.trajectory.position(1.0);
  std::printf("explorer: target set %s, %.3f ms; at t = 1 s the command is at (%.2f, %.2f, %.2f)\n",
              explorer.value().target().valid() ? "yes" : "no", step.value().timing.total_ms, p.x(), p.y(), p.z());
  return explorer.value().target().valid() && !start.value().added.empty() ? 0 : 1;
}
