#pragma once
// Reads the repository's real fisheye data (data/fisheye, see its README) for the tests.

#include <fstream>
#include <sstream>
#include <string>

namespace omnitopo::perception::testing {

/// data/fisheye/<rel> as a path.
inline std::string fisheyePath(const std::string& rel) { return std::string(OMNITOPO_DATA_DIR) + "/fisheye/" + rel; }

/// The whole text of data/fisheye/<rel>; empty if it cannot be read.
inline std::string readFisheyeText(const std::string& rel) {
  std::ifstream in(fisheyePath(rel), std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace omnitopo::perception::testing
