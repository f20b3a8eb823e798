#pragma once
// Where the dense baseline may fly: a horizontal slice of the grid at the flight height (the same 2.5D flight as
// the topological explorer's), one byte per column, kept up to date in the box each frame changed. A column is
// traversable when the vehicle's sphere (radius plus margin) there holds no cell that may be occupied and the
// disc of it at the flight height is all known free (above and below, unobserved cells are tolerated: the
// sensor's blind cones straight up and down). Shortest paths are 8-connected Dijkstra searches on the slice.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "omnitopo/baselines/dense/occupancy_grid.h"

namespace omnitopo::dense {

/// A column of the slice.
using Column = Eigen::Vector2i;

/// Shortest-path lengths from one source to a set of targets.
struct PathCosts {
  std::vector<double> metres;  ///< per target; infinity when unreachable
};

/// The slice.
class NavSlice {
 public:
  /// z: flight height (world, metres); clearance: sphere radius, metres.
  NavSlice(const OccupancyGrid& grid, double z, double clearance);
  /// Re-evaluates the columns `box` can have changed.
  void update(const OccupancyGrid& grid, const CellBox& box);
  double z() const noexcept { return z_; }
  bool inSlice(const Column& c) const noexcept { return c.x() >= 0 && c.y() >= 0 && c.x() < nx_ && c.y() < ny_; }
  Column columnOf(const Vec3& p) const noexcept;
  /// Centre of a column at the flight height.
  Vec3 centre(const Column& c) const noexcept;
  bool traversable(const Column& c) const noexcept { return inSlice(c) && free_[flat(c)] != 0; }
  /// The traversable column nearest to p within `radius` metres (the lowest y, then x, on ties) that `accept`,
  /// when given, accepts; if any.
  std::optional<Column> nearestTraversable(const Vec3& p, double radius,
                                           const std::function<bool(const Column&)>& accept = {}) const;
  /// No cell that may be occupied, and none outside the grid, lies on the segment a -> b at the flight height.
  bool lineOpen(const OccupancyGrid& grid, const Vec3& a, const Vec3& b) const;
  /// Every column the horizontal segment a -> b crosses is traversable.
  bool lineClear(const Vec3& a, const Vec3& b) const;

  /// Dijkstra from `source` until every target is settled (or nothing is left); afterwards pathTo() gives the
  /// column path to any settled column.
  PathCosts search(const Column& source, const std::vector<Column>& targets);
  /// Columns from the last search's source to `target` (which it settled), source first.
  std::vector<Column> pathTo(const Column& target) const;

  /// Bytes held (capacity): the slice and the search buffers.
  std::size_t bytes() const noexcept;

 private:
  std::size_t flat(const Column& c) const noexcept {
    return static_cast<std::size_t>(c.y()) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(c.x());
  }
  bool evaluate(const OccupancyGrid& grid, const Column& c) const;

  double z_ = 0.0, res_ = 0.1;
  Vec3 origin_ = Vec3::Zero();
  int nx_ = 0, ny_ = 0, iz_ = 0, nz_ = 0;
  std::vector<Cell> disc_, ball_;  // sphere offsets at dz = 0 and at dz != 0
  int reach_ = 0;                  // cells the sphere reaches from its centre
  std::vector<std::uint8_t> free_;
  std::vector<float> dist_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> touched_;
};

}  // namespace omnitopo::dense
