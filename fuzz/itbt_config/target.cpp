// Fuzz target: ITBT rig configuration text -> parseItbtConfig. Must never crash; an accepted rig is valid
// (checkRig) and every camera round-trips its optical axis.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "omnitopo/perception/itbt_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto rig = omnitopo::perception::parseItbtConfig(text, "fuzz.yaml");
  if (!rig.ok()) return 0;
  if (!omnitopo::perception::checkRig(rig.value()).ok()) __builtin_trap();
  for (const auto& cam : rig.value().cameras) {
    const auto uv = cam.model->project(omnitopo::Vec3(0, 0, 1));
    if (!uv) __builtin_trap();
    const auto ray = cam.model->unproject(*uv);
    if (ray && (*ray - omnitopo::Vec3(0, 0, 1)).norm() > 1e-6) __builtin_trap();
  }
  return 0;
}
