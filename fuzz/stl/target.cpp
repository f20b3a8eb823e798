// Fuzz target: STL bytes -> parseStl. Must never crash; accepted vertices are finite.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "omnitopo/sim/stl.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const auto mesh = omnitopo::sim::parseStl(bytes, "fuzz.stl");
  if (mesh.ok())
    for (const auto& tri : mesh.value())
      for (const auto& v : tri.v)
        if (!v.allFinite()) __builtin_trap();
  return 0;
}
