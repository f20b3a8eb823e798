// Fuzz target: world YAML text -> parseWorld (map files are checked but not read). Must never crash; an
// accepted world is valid and its start is clear; a small accepted world also builds a ground truth.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "omnitopo/sim/ground_truth.h"
#include "omnitopo/sim/world_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  omnitopo::sim::WorldLoadConfig cfg;
  cfg.load_map = false;
  const auto world = omnitopo::sim::parseWorld(text, "fuzz.yaml", "/nonexistent", cfg);
  if (!world.ok()) return 0;
  if (!world.value().validate().ok() || !omnitopo::sim::checkStartClear(world.value(), cfg.vehicle_radius).ok())
    __builtin_trap();
  omnitopo::sim::GroundTruthConfig gt_cfg;
  gt_cfg.resolution = 0.5;
  gt_cfg.max_cells = 200000;
  (void)omnitopo::sim::GroundTruth::build(world.value(), gt_cfg);
  return 0;
}
