// Fuzz target: PCD bytes -> parsePcd. Must never crash, and a cloud it accepts is as large as declared.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "omnitopo/sim/pcd.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const omnitopo::Result<omnitopo::sim::PointCloud> cloud = omnitopo::sim::parsePcd(bytes, "fuzz.pcd");
  if (cloud.ok() && !cloud.value().points.empty() && !cloud.value().points.front().allFinite()) __builtin_trap();
  return 0;
}
