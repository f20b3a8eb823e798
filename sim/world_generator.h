#pragma once
// Seeded families of indoor and outdoor worlds, so that the planner is tested on kinds of world rather than on
// the few instances in data/worlds: corridors with rooms behind doors, mazes, forests, offices and warehouses.
// A world is named "gen:KIND" or "gen:KIND:key=value,key=value" (for example gen:maze:seed=7,cells_x=8); every
// parameter the name leaves out is drawn from the seed within its kind's draw range. Spec: SIM-9.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "omnitopo/core/result.h"
#include "omnitopo/sim/world.h"

namespace omnitopo::sim {

/// The kinds of generated world.
enum class GeneratedKind {
  Rooms,      ///< a straight corridor with rooms on both sides behind doors; some neighbours share a door
  Maze,       ///< a perfect maze of square cells (depth-first spanning tree), optionally with loops
  Forest,     ///< vertical trunks with a minimum gap (the built-in forest's generator, at other sizes)
  Office,     ///< a ring corridor around a block of rooms, with rooms outside it, doors and cabinets
  Warehouse,  ///< a hall with rows of racks, aisles between them, cross-aisles and pillars
};

/// One parameter of a kind: a given value must lie in [lo, hi]; an omitted one is drawn uniformly in
/// [draw_lo, draw_hi] (a fixed default when they are equal), rounded for integer parameters.
struct GeneratorParam {
  const char* name;  ///< the key in a world name ("cells_x", "door_min", ...)
  ///@{
  double lo, hi;  ///< the range a value given in the name must lie in
  ///@}
  ///@{
  double draw_lo, draw_hi;  ///< the range an omitted value is drawn from (equal: a fixed default)
  ///@}
  bool integer;     ///< drawn and given values are whole numbers
  const char* doc;  ///< unit and meaning
};

/// A parsed generated-world name.
struct GeneratorSpec {
  GeneratedKind kind = GeneratedKind::Rooms;  ///< the family
  std::optional<std::uint64_t> seed;          ///< the world's seed; the run's seed when the name gives none
  std::map<std::string, double> given;        ///< parameter values fixed by the name
};

/// A doorway: the gap in a wall, centred at `centre` (x, y), `width` metres wide.
struct Doorway {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< the middle of the gap (x, y), metres
  double width = 0.0;                                ///< the gap's width, metres
};

/// A generated world and what it promises (SIM-9).
struct GeneratedWorld {
  World world;                           ///< the boxes, cylinders and walls, with bounds and start
  std::map<std::string, double> params;  ///< every parameter's value, given or drawn
  std::vector<Vec3> places;              ///< a point in every room, cell, aisle: each reachable by the body
  std::vector<Doorway> doors;            ///< every doorway (rooms, office)
};

/// The kind names in the order of GeneratedKind: rooms, maze, forest, office, warehouse.
std::vector<std::string> generatedKindNames();
/// The parameters of a kind, in the order the seed draws them.
const std::vector<GeneratorParam>& generatorParams(GeneratedKind kind);
/// One line describing a kind and its parameters (for `omnitopo worlds`).
std::string generatedKindDescription(GeneratedKind kind);

/// True for a name that starts with "gen:".
bool isGeneratedWorldName(const std::string& name);
/// Parses "gen:KIND[:key=value,...]"; the keys are "seed" and the kind's parameters. An Error names the bad key
/// or value and lists what is allowed.
Result<GeneratorSpec> parseGeneratedWorldName(const std::string& name);
/// The world of spec with the given seed (spec.seed wins when set). Error when parameter values are outside
/// their ranges or do not fit together (naming the parameter).
Result<GeneratedWorld> generateWorld(const GeneratorSpec& spec, std::uint64_t seed);
/// parseGeneratedWorldName, then generateWorld.
Result<GeneratedWorld> generateWorld(const std::string& name, std::uint64_t seed);

}  // namespace omnitopo::sim
