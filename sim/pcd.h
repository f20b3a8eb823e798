#pragma once
// Reader for PCD point-cloud files (PCL's format, v0.7): DATA ascii, binary and binary_compressed; fields
// x y z of TYPE F (SIZE 4 or 8), other fields skipped. Bytes in, so that hostile input can be fuzzed: every
// declared size is checked against the bytes present before anything is allocated.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"

namespace omnitopo::sim {

/// The finite points of a PCD file, in its own frame (metres), and how many non-finite points were skipped.
struct PointCloud {
  std::vector<Point3f> points;         ///< finite points, file order
  std::size_t non_finite_skipped = 0;  ///< points with a NaN or Inf coordinate (PCL's "invalid"), not kept
  /// Bytes held (capacity).
  std::size_t memoryBytes() const { return points.capacity() * sizeof(Point3f); }
};

/// Parses PCD bytes; `source` names the input in errors ("map.pcd"), which carry "source:line" for header
/// problems. Memory used is at most proportional to bytes.size().
Result<PointCloud> parsePcd(std::string_view bytes, const std::string& source);

/// Reads and parses a PCD file; errors name the path.
Result<PointCloud> readPcdFile(const std::string& path);

/// Reads a whole file into memory (at most max_bytes); errors name the path.
Result<std::string> readFileBytes(const std::string& path, std::size_t max_bytes = std::size_t{1} << 31);

}  // namespace omnitopo::sim
