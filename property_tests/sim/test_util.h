#pragma once
// Helpers for the simulator tests: temporary files, small worlds.

#include <filesystem>
#include <fstream>
#include <string>

#include "omnitopo/sim/ground_truth.h"
#include "omnitopo/sim/world.h"

namespace omnitopo::sim::test {

/// A world file of the data folder's worlds/.
inline std::string dataWorld(const std::string& file) { return std::string(OMNITOPO_DATA_DIR) + "/worlds/" + file; }

/// A fresh temporary folder for one test.
inline std::filesystem::path tempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("omnitopo_sim_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes bytes to dir/file and returns the path.
inline std::string writeFile(const std::filesystem::path& dir, const std::string& file, const std::string& bytes) {
  const std::filesystem::path p = dir / file;
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

/// A closed box room: walls 0.2 m thick around [0, size] (floor and ceiling included), bounds = the inside.
inline World closedRoom(const Vec3& size) {
  World w;
  w.name = "room";
  w.bounds = Box{Vec3::Zero(), size};
  w.start = 0.5 * size;
  const double t = 0.2;
  for (int k = 0; k < 3; ++k) {
    Box lo{Vec3::Constant(-t), size + Vec3::Constant(t)};
    Box hi = lo;
    lo.max[k] = 0.0;
    hi.min[k] = size[k];
    w.boxes.push_back(lo);
    w.boxes.push_back(hi);
  }
  return w;
}

/// The ground truth of a 6 x 6 x 3 m closed room with a pillar and a box (built once, shared by the tests).
inline const GroundTruth& furnishedRoom() {
  static const GroundTruth gt = [] {
    World w = closedRoom(Vec3(6, 6, 3));
    w.cylinders.push_back(Cylinder{{4.0, 2.0}, 0.3, 0.0, 3.0});
    w.boxes.push_back(Box{Vec3(1.0, 4.0, 0.0), Vec3(2.0, 5.0, 1.5)});
    return GroundTruth::build(w).value();
  }();
  return gt;
}

}  // namespace omnitopo::sim::test
