#pragma once
// One entry point for "a world by name or file", as a command line takes it.

#include <cstdint>
#include <string>

#include "omnitopo/core/result.h"
#include "omnitopo/sim/world.h"
#include "omnitopo/sim/world_yaml.h"

namespace omnitopo::sim {

/// A path ending in .yaml or .yml is loaded with loadWorld; a name starting with gen: is a generated world
/// (generateWorld; the seed is the world's unless the name gives one); anything else is a built-in world name
/// (makeBuiltinWorld with the seed). Errors name the file, the bad key or list the built-in names.
Result<World> makeWorld(const std::string& name_or_path, std::uint64_t seed, const WorldLoadConfig& cfg = {});

}  // namespace omnitopo::sim
