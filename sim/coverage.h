#pragma once
// Coverage from ground truth, never from the planner: the volume the vehicle can reach from the start, and
// the part of it that noise-free sensor rays have passed through.

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "omnitopo/core/result.h"
#include "omnitopo/core/state_bytes.h"
#include "omnitopo/sim/cell_set.h"
#include "omnitopo/sim/ground_truth.h"

namespace omnitopo::sim {

/// The reachable volume: sphere centres connected to the start, and the cells the body can occupy.
struct ReachableSet {
  double vehicle_radius = 0.15;  ///< metres, the radius it was computed for
  CellSet centres;  ///< cells (centres inside the bounds) where the vehicle sphere fits, 6-connected to the start
  CellSet volume;   ///< centres dilated by the vehicle radius: cells the body can reach
  /// Bytes held (capacity).
  std::size_t memoryBytes() const noexcept { return centres.memoryBytes() + volume.memoryBytes(); }
};

/// Flood fill (6-connectivity) from the start through cells whose centre is inside the bounds and admits a
/// free sphere of vehicle_radius; then dilation by the radius. Error when the start itself is not free.
Result<ReachableSet> computeReachable(const GroundTruth& gt, const Vec3& start, double vehicle_radius = 0.15);

/// Observed cells (any free cell a noise-free ray passed through) and coverage of the reachable volume.
/// Holds a pointer to the ground truth, which must outlive it.
class CoverageTracker {
 public:
  /// Nothing observed yet. Precondition (SIM-6): reachable was computed on gt (same cell count).
  CoverageTracker(const GroundTruth& gt, ReachableSet reachable);

  /// Marks free cell i as observed (the sensor's traversal calls this for every free cell a ray crosses).
  void markObserved(std::size_t i) noexcept {
    if (observed_.insert(i) && reachable_.volume.test(i)) ++observed_reachable_;
  }
  /// Casts noise-free rays with directions dirs_B (body frame, unit) from the true pose up to d_max metres and
  /// marks what they pass through. Use the sensor's capture() instead to share its rays.
  void observeRays(const Eigen::Isometry3d& T_W_B_true, const std::vector<Vec3>& dirs_B, double d_max);

  /// |observed ∩ reachable| / |reachable|, in [0, 1].
  double coverage() const noexcept;
  /// |observed ∩ reachable| x cell volume, m^3.
  double exploredVolumeM3() const noexcept;
  /// |reachable| x cell volume, m^3.
  double reachableVolumeM3() const noexcept;
  /// Number of observed cells, reachable or not.
  std::size_t observedCount() const noexcept { return observed_.count(); }
  /// |observed ∩ reachable volume|, cells.
  std::size_t observedReachableCount() const noexcept { return observed_reachable_; }
  /// The reachable volume coverage is measured against.
  const ReachableSet& reachable() const noexcept { return reachable_; }
  /// Every cell observed so far.
  const CellSet& observed() const noexcept { return observed_; }
  /// Bytes held (capacity): observed and reachable sets.
  std::size_t memoryBytes() const noexcept { return observed_.memoryBytes() + reachable_.memoryBytes(); }
  /// The observed cells for a checkpoint (CKPT-3); the reachable set is computed again from the world.
  void saveState(StateWriter& out) const;
  /// Replaces the observed cells with saveState's bytes. A fault (cut short, another cell count) is left in the
  /// reader and the tracker is unchanged.
  void loadState(StateReader& in);

 private:
  const GroundTruth* gt_;
  ReachableSet reachable_;
  CellSet observed_;
  std::size_t observed_reachable_ = 0;
};

}  // namespace omnitopo::sim
