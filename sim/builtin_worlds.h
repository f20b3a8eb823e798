#pragma once
// Built-in generated worlds, seeded: the same name, config and seed give the same world bit for bit.

#include <cstdint>
#include <string>
#include <vector>

#include "omnitopo/core/result.h"
#include "omnitopo/sim/world.h"

namespace omnitopo::sim {

/// A subterranean tunnel network carved into solid rock: corridors on a jittered lattice of junctions joined by
/// a random spanning tree (so every corridor connects to the start) plus some loops, each edge with a bend,
/// and dead-end stubs. Floor and ceiling are the bounds' z faces.
struct TunnelConfig {
  ///@{
  double size_x = 120.0, size_y = 53.0, size_z = 3.0;  ///< bounds [0, size], metres
  ///@}
  ///@{
  int junctions_x = 6, junctions_y = 3;  ///< lattice of junctions (1 to 100 per axis, spacing >= width_max + 1 m)
  ///@}
  ///@{
  double width_min = 2.0, width_max = 5.0;  ///< corridor width range (drawn uniformly per corridor), metres
  ///@}
  double loop_probability = 0.2;  ///< chance a lattice edge outside the tree is added
  int dead_ends = 6;              ///< number of dead-end stubs
  double start_z = 1.5;           ///< start height, metres
  /// Names the bad field.
  Status validate() const;
};

/// Vertical trunks at a given density with a minimum gap, and a clearing around the start at the centre.
struct ForestConfig {
  ///@{
  double size_x = 50.0, size_y = 50.0, size_z = 2.0;  ///< bounds [0, size], metres
  ///@}
  double density_per_m2 = 0.04;  ///< trunks per square metre (0.04: 100 trunks on 50 x 50 m)
  ///@{
  double radius_min = 0.15, radius_max = 0.35;  ///< trunk radius range (drawn uniformly per trunk), metres
  ///@}
  double min_gap = 1.0;          ///< metres between trunk surfaces (the vehicle always passes)
  double clearing_radius = 3.0;  ///< metres around the start without trunks
  double start_z = 1.0;          ///< start height, metres
  /// Names the bad field.
  Status validate() const;
};

/// The built-in tunnel stretched to length_m (x) with one junction column per 20 m (at least one), for the
/// scaling benchmark; 120 m gives the default TunnelConfig. Precondition: length_m >= 10.
TunnelConfig tunnelOfLength(double length_m);
/// A tunnel network of the given size; precondition: cfg.validate() is ok.
World makeTunnel(const TunnelConfig& cfg, std::uint64_t seed);
/// A forest; precondition: cfg.validate() is ok.
World makeForest(const ForestConfig& cfg, std::uint64_t seed);
/// A 10 x 4 x 2.5 m corridor with one bend and a side room behind a 0.8 m door (no randomness).
World makeCorridor();

/// Names accepted by makeBuiltinWorld, sorted.
std::vector<std::string> builtinWorldNames();
/// One line describing a built-in world; empty for an unknown name.
std::string builtinWorldDescription(const std::string& name);
/// The named built-in world with default config; error for an unknown name (listing the known ones).
Result<World> makeBuiltinWorld(const std::string& name, std::uint64_t seed);

}  // namespace omnitopo::sim
