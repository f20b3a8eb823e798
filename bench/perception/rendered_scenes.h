#pragma once
// Scenes for the perception figures: the OmniNxt rig (data/fisheye/omninxt, 190 degrees, body = its IMU, z up)
// rendered in the simulator's worlds at seeded free poses.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "omnitopo/perception/rig.h"
#include "omnitopo/sim/ground_truth.h"
#include "omnitopo/sim/world.h"

namespace omnitopo::bench_perception {

/// data/<rel> as a path.
std::string dataPath(const std::string& rel);
/// The whole text of data/<rel>; empty when it cannot be read.
std::string readData(const std::string& rel);
/// The OmniNxt rig at `scale` of its 1280 x 720 calibration.
perception::Rig omninxtRig(double scale);
/// The ITBT rig (data/fisheye/itbt_sample/config.yaml).
perception::Rig itbtRig();

/// A world and its ground truth.
struct Scene {
  sim::World world;
  sim::GroundTruth gt;
};
/// A built-in world by name and seed, or a world of data/worlds by file name ("maze_6x6.yaml").
Scene loadScene(const std::string& name, std::uint64_t seed);
/// n body poses (identity rotation, as the simulator flies) whose centre keeps `clearance` metres from all
/// geometry and lies in the reachable space of the world's start, drawn from seed.
std::vector<Eigen::Isometry3d> freePoses(const Scene& scene, std::size_t n, double clearance, std::uint64_t seed);

}  // namespace omnitopo::bench_perception
