#pragma once
// Frontier cells of the dense map (free cells with an unobserved 6-neighbour inside the grid), kept up to date in
// the box each frame changed, and their clusters (26-connected components, large ones split along their main
// horizontal axis, FUEL's rule). Cells of a cluster that could not be explored are marked dormant and left out of
// later clusters until they stop being frontier or the explorer wakes them all for another pass.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "omnitopo/baselines/dense/occupancy_grid.h"

namespace omnitopo::dense {

/// How frontier cells are grouped.
struct ClusterConfig {
  std::size_t min_cells = 40;  ///< smaller clusters are ignored (FUEL: cluster_min 100 at 0.1 m)
  double max_radius_xy = 2.0;  ///< a cluster with a cell farther than this from its centroid is split, metres
  Status validate() const;
};

/// One cluster of frontier cells.
struct FrontierCluster {
  std::vector<std::uint32_t> cells;  ///< grid indices
  Vec3 centroid = Vec3::Zero();      ///< world, metres
};

/// The frontier flags of a grid.
class FrontierMap {
 public:
  explicit FrontierMap(const OccupancyGrid& grid);
  /// Re-evaluates every cell of `box` grown by one cell (the cells whose flag can have changed).
  void update(const OccupancyGrid& grid, const CellBox& box);
  bool isFrontier(std::size_t i) const noexcept { return frontier_.test(i); }
  bool isDormant(std::size_t i) const noexcept { return dormant_.test(i); }
  /// Marks the cells that are still frontier dormant.
  void makeDormant(const std::vector<std::uint32_t>& cells);
  /// Frontier cells that are dormant.
  std::size_t dormantCount() const noexcept;
  /// Every dormant cell is a candidate again; returns how many there were.
  std::size_t wakeAll() noexcept;
  std::size_t frontierCount() const noexcept { return count_; }
  /// Clusters of the frontier cells that are not dormant.
  std::vector<FrontierCluster> clusters(const OccupancyGrid& grid, const ClusterConfig& cfg);
  /// Bytes held (capacity).
  std::size_t bytes() const noexcept;

 private:
  bool evaluate(const OccupancyGrid& grid, const Cell& c) const;
  void split(const OccupancyGrid& grid, FrontierCluster cluster, const ClusterConfig& cfg,
             std::vector<FrontierCluster>& out) const;

  Bitset frontier_, dormant_, visited_;
  std::size_t count_ = 0;
  std::vector<std::uint32_t> queue_;
};

}  // namespace omnitopo::dense
