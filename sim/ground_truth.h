#pragma once
// Ground truth: a voxel grid over the world's bounds plus a margin, built once from the world's geometry.
// One byte per cell: the squared distance (in cells) from the cell's centre to the nearest occupied cell's
// centre, capped at 255; 0 means occupied. Occupied cells are solid cubes for every query here.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "omnitopo/core/contract.h"
#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/sim/world.h"

namespace omnitopo::sim {

/// How the ground truth grid is built.
struct GroundTruthConfig {
  double resolution = 0.1;              ///< cell edge, metres
  double margin = 1.0;                  ///< metres of grid around the bounds (beyond it, space is free)
  std::size_t max_cells = 400'000'000;  ///< a larger grid is refused (memory: one byte per cell)
  /// Metres: a map point marks every cell whose centre is within this distance of it (0: only its own cell,
  /// the world format's rule). Closes gaps in sparse scanned clouds; a non-default value must be reported.
  double point_radius = 0.0;
  /// Names the bad field.
  Status validate() const;
};

/// Integer cell coordinates.
using Cell = Eigen::Vector3i;

/// Result of a ray cast: the first occupied cell along the ray within the range, if any.
struct RayHit {
  bool hit = false;      ///< an occupied cell was entered before max_range
  double range = 0.0;    ///< metres from the origin to where the ray enters that cell (max_range if no hit)
  std::size_t cell = 0;  ///< linear index of the hit cell (valid when hit)
};

/// The occupancy and distance grid of a world (see the file comment).
class GroundTruth {
 public:
  /// Rasterises the world: boxes and cylinders mark every cell they overlap, map points their cell, triangles
  /// every cell they intersect (surface voxelisation); in a solid world cells are rock unless their centre is
  /// in a carved passage. Refuses grids above cfg.max_cells. Precondition (SIM-1): world.validate() is ok.
  static Result<GroundTruth> build(const World& world, const GroundTruthConfig& cfg = {});
  /// A grid from an explicit occupancy (x fastest, then y, then z), for tests and tools.
  static Result<GroundTruth> fromOccupancy(const Vec3& origin, double resolution, const Cell& dims,
                                           const std::vector<bool>& occupied, const Box& bounds);

  /// Cell edge, metres.
  double resolution() const noexcept { return res_; }
  /// World position of the grid's minimum corner, metres.
  const Vec3& origin() const noexcept { return origin_; }
  /// Number of cells along x, y, z.
  const Cell& dims() const noexcept { return dims_; }
  /// Number of cells, dims().prod(); linear indices run from 0 to cellCount() - 1.
  std::size_t cellCount() const noexcept { return dist_.size(); }
  /// The world's exploration box (coverage counts only cells whose centre is inside it).
  const Box& bounds() const noexcept { return bounds_; }

  /// Cell c lies in the grid (every coordinate in [0, dims)).
  bool inGrid(const Cell& c) const noexcept { return (c.array() >= 0).all() && (c.array() < dims_.array()).all(); }
  /// The cell containing p (may be outside the grid).
  Cell cellOf(const Vec3& p) const noexcept {
    return Cell(static_cast<int>(std::floor((p.x() - origin_.x()) / res_)),
                static_cast<int>(std::floor((p.y() - origin_.y()) / res_)),
                static_cast<int>(std::floor((p.z() - origin_.z()) / res_)));
  }
  /// World position of the centre of cell c, metres (c may be outside the grid).
  Vec3 cellCenter(const Cell& c) const noexcept { return origin_ + (c.cast<double>().array() + 0.5).matrix() * res_; }
  /// Linear index of cell c (x fastest, then y, then z); precondition: inGrid(c) (not checked).
  std::size_t index(const Cell& c) const noexcept {
    return static_cast<std::size_t>(c.x()) +
           static_cast<std::size_t>(dims_.x()) *
               (static_cast<std::size_t>(c.y()) +
                static_cast<std::size_t>(dims_.y()) * static_cast<std::size_t>(c.z()));
  }
  /// The cell of a linear index, the inverse of index(); precondition: index < cellCount().
  Cell cellAt(std::size_t index) const noexcept {
    const auto nx = static_cast<std::size_t>(dims_.x());
    const auto ny = static_cast<std::size_t>(dims_.y());
    return Cell(static_cast<int>(index % nx), static_cast<int>((index / nx) % ny), static_cast<int>(index / (nx * ny)));
  }
  /// Occupied cell (outside the grid: false, space there is free).
  bool occupied(const Cell& c) const noexcept { return inGrid(c) && dist_[index(c)] == 0; }
  /// Occupied cell by linear index; precondition: i < cellCount() (not checked).
  bool occupiedIndex(std::size_t i) const noexcept { return dist_[i] == 0; }
  /// The occupied cube containing p, if any.
  bool occupiedAt(const Vec3& p) const noexcept { return occupied(cellOf(p)); }
  /// Squared distance in cells from the centre of cell i to the nearest occupied centre, capped at 255.
  std::uint8_t squaredCellDistance(std::size_t i) const noexcept { return dist_[i]; }

  /// The largest distance distance() reports, metres: sqrt(255) cells.
  double maxDistance() const noexcept { return std::sqrt(255.0) * res_; }
  /// Distance from the centre of p's cell to the nearest occupied cell's centre, metres, capped at
  /// maxDistance() (within half a cell diagonal of the distance from p itself). Outside the grid: maxDistance().
  double distance(const Vec3& p) const noexcept;
  /// True when a sphere of radius r (metres) at p intersects no occupied cube (touching is free). Exact for
  /// the voxel model; O(1) away from obstacles.
  bool isSphereFree(const Vec3& p, double r) const;
  /// The same test at the centre of cell c (the flood fill's test), with r in metres.
  bool isSphereFreeAtCell(const Cell& c, double r) const;

  /// First occupied cell along the ray from origin in direction dir (unit) within max_range (metres);
  /// Amanatides-Woo voxel traversal. Rays are clipped to the grid: space outside it is free.
  RayHit castRay(const Vec3& origin, const Vec3& dir, double max_range) const {
    return traverse(origin, dir, max_range, [](std::size_t) {});
  }
  /// castRay that also calls visit(index) for every free cell the ray passes through before the hit or
  /// max_range, in order.
  template <class Visit>
  RayHit traverse(const Vec3& origin, const Vec3& dir, double max_range, Visit&& visit) const;

  /// Bytes held (capacity).
  std::size_t memoryBytes() const noexcept { return dist_.capacity() * sizeof(std::uint8_t); }

 private:
  GroundTruth() = default;
  void computeDistances();

  double res_ = 0.1;
  Vec3 origin_ = Vec3::Zero();
  Cell dims_ = Cell::Zero();
  Box bounds_;
  std::vector<std::uint8_t> dist_;
};

template <class Visit>
RayHit GroundTruth::traverse(const Vec3& origin, const Vec3& dir, double max_range, Visit&& visit) const {
  OMNITOPO_EXPECTS("SIM-3",
                   origin.allFinite() && dir.allFinite() && std::abs(dir.norm() - 1.0) < 1e-6 && max_range >= 0.0);
  RayHit out;
  out.range = max_range;
  // Clip [0, max_range] to the grid box (slab method).
  double t0 = 0.0;
  double t1 = max_range;
  const Vec3 hi = origin_ + dims_.cast<double>() * res_;
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0.0) {
      if (origin[a] < origin_[a] || origin[a] >= hi[a]) return out;
      continue;
    }
    double ta = (origin_[a] - origin[a]) / dir[a];
    double tb = (hi[a] - origin[a]) / dir[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 < t1) && !(t0 == 0.0 && t1 == 0.0 && inGrid(cellOf(origin)))) return out;
  const Vec3 entry = origin + t0 * dir;
  Cell c = cellOf(entry);
  c = c.cwiseMax(Cell::Zero()).cwiseMin(dims_ - Cell::Ones());
  Cell step;
  Vec3 t_max;
  Vec3 t_delta;
  for (int a = 0; a < 3; ++a) {
    if (dir[a] > 0.0) {
      step[a] = 1;
      t_max[a] = (origin_[a] + (c[a] + 1) * res_ - origin[a]) / dir[a];
      t_delta[a] = res_ / dir[a];
    } else if (dir[a] < 0.0) {
      step[a] = -1;
      t_max[a] = (origin_[a] + c[a] * res_ - origin[a]) / dir[a];
      t_delta[a] = -res_ / dir[a];
    } else {
      step[a] = 0;
      t_max[a] = std::numeric_limits<double>::infinity();
      t_delta[a] = std::numeric_limits<double>::infinity();
    }
  }
  double t = t0;
  const auto nx = static_cast<std::ptrdiff_t>(dims_.x());
  const auto nxy = nx * static_cast<std::ptrdiff_t>(dims_.y());
  const std::ptrdiff_t stride[3] = {1, nx, nxy};
  auto idx = static_cast<std::ptrdiff_t>(index(c));
  for (;;) {
    if (dist_[static_cast<std::size_t>(idx)] == 0) {
      out.hit = true;
      out.range = t;
      out.cell = static_cast<std::size_t>(idx);
      break;
    }
    visit(static_cast<std::size_t>(idx));
    int a = 0;
    if (t_max[1] < t_max[a]) a = 1;
    if (t_max[2] < t_max[a]) a = 2;
    if (t_max[a] >= t1) break;
    t = t_max[a];
    t_max[a] += t_delta[a];
    c[a] += step[a];
    if (c[a] < 0 || c[a] >= dims_[a]) break;
    idx += step[a] * stride[a];
  }
  OMNITOPO_ENSURES("SIM-3", out.range <= max_range && (!out.hit || dist_[out.cell] == 0));
  return out;
}

}  // namespace omnitopo::sim
