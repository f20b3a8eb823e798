#include "omnitopo/sim/world_source.h"

#include "omnitopo/sim/builtin_worlds.h"
#include "omnitopo/sim/world_generator.h"

namespace omnitopo::sim {

namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

Result<World> makeWorld(const std::string& name_or_path, std::uint64_t seed, const WorldLoadConfig& cfg) {
  if (endsWith(name_or_path, ".yaml") || endsWith(name_or_path, ".yml")) return loadWorld(name_or_path, cfg);
  if (isGeneratedWorldName(name_or_path)) {
    auto g = generateWorld(name_or_path, seed);
    if (!g.ok()) return g.error();
    return std::move(g).value().world;
  }
  return makeBuiltinWorld(name_or_path, seed);
}

}  // namespace omnitopo::sim
