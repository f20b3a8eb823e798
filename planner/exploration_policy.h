#pragma once
// The interface both exploration methods implement (DESIGN.md): one frame in, one command out, with the
// per-module timings of that iteration and the bytes the method's map holds. The simulator and the
// benchmarks drive every method through it, on the same frames.

#include <cstddef>
#include <string>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/planner/trajectory.h"

namespace omnitopo::planner {

/// Milliseconds spent in one planning iteration, split as the paper's Table II.
struct IterationTiming {
  double map_update_ms = 0.0;   ///< descriptor (or map fusion), graph update, frontier generation, correction
  double global_path_ms = 0.0;  ///< target selection and global path
  double local_traj_ms = 0.0;   ///< local trajectory
  double total_ms = 0.0;        ///< the whole iteration
};

/// Bytes held by a method's map, split as the paper's Table I.
struct MapMemory {
  std::size_t graph = 0;       ///< global structure (topological graph, or dense grid)
  std::size_t local_grid = 0;  ///< local structures (descriptor, local grid, trajectory)
  /// graph + local_grid, bytes.
  std::size_t total() const { return graph + local_grid; }
};

/// What the vehicle should do from now on.
struct Command {
  Trajectory trajectory;   ///< to follow from the frame's time on
  bool replanned = false;  ///< the trajectory is new this iteration
  bool finished = false;   ///< exploration is complete: no frontier left
};

/// The result of one iteration.
struct Step {
  Command command;         ///< what to fly from the frame's time on
  IterationTiming timing;  ///< where this iteration's time went, milliseconds
  MapMemory memory;        ///< bytes the method's map holds after this iteration
};

/// An exploration method.
class ExplorationPolicy {
 public:
  virtual ~ExplorationPolicy() = default;
  /// One planning iteration on a frame (stamps increasing). Error on a frame it cannot use (bad attitude).
  virtual Result<Step> step(const Frame& frame) = 0;
  /// The method's name as reports print it ("topo", "dense").
  virtual std::string name() const = 0;
};

}  // namespace omnitopo::planner
