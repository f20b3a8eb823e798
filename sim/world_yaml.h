#pragma once
// Loader for the world format, version 1 (data/worlds/README.md). Every error names the file, the line
// and column (1-based) and the field; unknown keys are errors, never ignored.

#include <cstddef>
#include <string>
#include <string_view>

#include "omnitopo/core/result.h"
#include "omnitopo/sim/world.h"

namespace omnitopo::sim {

/// How a world file is loaded and checked.
struct WorldLoadConfig {
  double vehicle_radius = 0.15;                       ///< metres; the start must be this far from all geometry
  bool load_map = true;                               ///< false: check the map section but do not read the file
  std::size_t max_yaml_bytes = std::size_t{1} << 22;  ///< a larger world file is rejected (4 MiB)
  std::size_t max_map_bytes = std::size_t{1} << 31;   ///< a larger map file is rejected (2 GiB)
  /// Names the bad field.
  Status validate() const;
};

/// Loads a world file; a map file is read relative to the file's folder. The world is validated (bounds,
/// start inside the bounds) and the start is checked against all geometry with the vehicle radius.
Result<World> loadWorld(const std::string& yaml_path, const WorldLoadConfig& cfg = {});

/// Parses world YAML text; `source` names it in errors, `base_dir` is where a relative map path is resolved.
Result<World> parseWorld(std::string_view yaml_text, const std::string& source, const std::string& base_dir,
                         const WorldLoadConfig& cfg = {});

}  // namespace omnitopo::sim
