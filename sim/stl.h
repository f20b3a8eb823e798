#pragma once
// Reader for STL meshes, ASCII and binary. Bytes in, so that hostile input can be fuzzed: a binary file's
// declared triangle count is checked against its length before anything is allocated.

#include <string>
#include <string_view>
#include <vector>

#include "omnitopo/core/result.h"
#include "omnitopo/sim/geometry.h"

namespace omnitopo::sim {

/// Parses STL bytes (binary when the length is exactly 84 + 50 x the declared count, else ASCII "solid ...");
/// `source` names the input in errors, which carry "source:line" for ASCII. Non-finite vertices are an error.
Result<std::vector<Triangle>> parseStl(std::string_view bytes, const std::string& source);

/// Reads and parses an STL file; errors name the path.
Result<std::vector<Triangle>> readStlFile(const std::string& path);

}  // namespace omnitopo::sim
