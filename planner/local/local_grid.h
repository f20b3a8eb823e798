#pragma once
// The local grid (spec/local.md LOCAL-1, LOCAL-2; paper "Local Trajectory Planning"): a window around the
// vehicle filled from ONE frame's points only (no history), with an exact Euclidean distance field to the
// occupied cells for the optimiser's clearance and the certificate's bound. Memory is allocated once for the
// configured window and reused frame to frame.
//
// What counts as an obstacle: only observed points (the paper's rule), and only where enough points fall in a
// cell's 3x3x3 neighbourhood (min_support, and near_support_m2 / r² at range r: a surface near the body gives
// hundreds of points per cell, uniformly random outliers a few), so that stereo outliers do not put an obstacle
// at the vehicle. Space
// the sensor did not see (beyond its range, below its elevation band, behind a surface) is free inside the window;
// space outside the window is not known at all, so nothing may leave it (queries outside return a negative clearance).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/solvers/trajectory/clearance_field.h"

namespace omnitopo::planner {

/// Window size and resolution; validate() before use.
struct LocalGridConfig {
  double size_xy = 6.0;          ///< window side in x and y, metres
  double size_z = 2.0;           ///< window height, metres (level flight: a metre above and below the body)
  double resolution = 0.1;       ///< cell side, metres
  double bound_range_m = 0.5;    ///< clearanceBound is exact up to this distance (less half a cell diagonal)
  int min_support = 2;           ///< points a cell's 3x3x3 neighbourhood needs to be an obstacle (1: every point)
  double near_support_m2 = 1.0;  ///< and at range r from the body at least near_support_m2 / r² of them (0: off)
  /// The usable window keeps this far inside the flight bounds' faces, beyond which the grid reaches
  /// LocalGrid::faceMargin(): half a cell, metres.
  double boundsMargin() const { return 0.5 * resolution; }
  /// Names the bad field; vehicle_radius (metres, VehicleLimits::radius) is the clearance free space keeps.
  Status validate(double vehicle_radius) const;
};

/// Counts of the last build.
struct LocalGridStats {
  std::size_t points_used = 0;        ///< points that fell inside the grid (which reaches beyond window())
  std::size_t points_outside = 0;     ///< finite points outside the window (ignored)
  std::size_t points_non_finite = 0;  ///< NaN or Inf points (ignored)
  std::size_t cells_unsupported = 0;  ///< cells with points but too few around them (outliers; not obstacles)
  std::size_t occupied_cells = 0;     ///< cells with enough support: the obstacles
};

/// A sliding-window occupancy grid with its distance field, rebuilt from each frame.
class LocalGrid : public trajopt::ClearanceField {
 public:
  /// Free space keeps vehicle_radius (metres, VehicleLimits::radius) from every occupied cell. Error when cfg is
  /// invalid for it.
  static Result<LocalGrid> create(const LocalGridConfig& cfg, double vehicle_radius);

  /// Rebuild from this frame only: the window is centred on the body (aligned to the resolution), clipped to
  /// bounds_W grown by faceMargin() when given (the flight volume), and the usable window to bounds_W shrunk by
  /// boundsMargin(). Error when the pose is not finite or the body is outside bounds_W.
  Status build(const Frame& frame, const std::optional<Eigen::AlignedBox3d>& bounds_W = std::nullopt);

  /// The window of the last build (world frame, metres).
  const Eigen::AlignedBox3d& window() const { return window_; }
  /// True when p_W lies in window() (faces included): where the grid may judge clearance.
  bool inside(const Vec3& p_W) const { return window_.contains(p_W); }
  /// The distance field the optimiser's clearance() reads (exact transform over the whole grid); build() does
  /// not compute it, so that a frame that needs no optimisation does not pay for it.
  void computeDistanceField();
  /// The same over the cells that meet region_W only (obstacles outside it are not seen, so distances are exact
  /// up to the distance from the region's faces); clearance() outside the region falls with the distance to it.
  void computeDistanceField(const Eigen::AlignedBox3d& region_W);
  /// True once computeDistanceField() ran after the last build().
  bool hasDistanceField() const { return field_ready_; }
  /// Precondition: hasDistanceField(). Distance from p_W to the nearest occupied cell's centre, linearly
  /// interpolated between cell centres, less
  /// half a cell diagonal (the point may lie anywhere in its cell); outside the window it falls with the
  /// distance to the window. A large value (the window's diagonal) when nothing is occupied.
  double clearance(const Vec3& p_W, Vec3* grad_W) const override;
  /// A lower bound on the distance from p_W to any point of an occupied cell: the distance to the nearest
  /// occupied centre less half a cell diagonal, exact up to bound_range_m (a centre farther away counts as
  /// bound_range_m away); negative outside the window. Reads the occupancy only, not the distance field.
  double clearanceBound(const Vec3& p_W) const;
  /// Inside the window and clearanceBound(p_W) ≥ vehicle_radius + margin.
  bool free(const Vec3& p_W, double margin = 0.0) const;
  /// The occupied cell's centre nearest to p_W among all cells (brute force; for tests), nullopt if none.
  std::optional<Vec3> nearestOccupiedBruteForce(const Vec3& p_W) const;

  /// The configuration it was created with.
  const LocalGridConfig& config() const { return cfg_; }
  /// Metres: free space is at least this far from every occupied cell.
  double vehicleRadius() const { return vehicle_radius_; }
  /// The usable window keeps this far from the grid's faces: one radius and one cell, metres.
  double faceMargin() const { return vehicle_radius_ + cfg_.resolution; }
  /// Counts of the last build().
  const LocalGridStats& stats() const { return stats_; }
  /// Bytes held (capacity of the buffers; constant after create()).
  std::size_t bytes() const;
  /// LOCAL-1, LOCAL-2: dimensions within capacity, occupied cells at distance 0, the field consistent.
  void checkInvariants() const;

 private:
  LocalGrid(const LocalGridConfig& cfg, double vehicle_radius);
  static constexpr int kBlock = 4;  // side of the blocks that say whether any of their cells is occupied
  int blocksXY() const { return (cap_xy_ + kBlock - 1) / kBlock; }
  std::size_t blockIndex(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * blocksXY() + j) * blocksXY() + i;
  }
  std::size_t index(int i, int j, int k) const { return (static_cast<std::size_t>(k) * ny_ + j) * nx_ + i; }
  Vec3 centre(int i, int j, int k) const;
  // Squared distance in cells at a cell clamped into the grid.
  double dist2At(int i, int j, int k) const;

  LocalGridConfig cfg_;
  double vehicle_radius_ = 0.0;
  int cap_xy_ = 0, cap_z_ = 0;    // capacity in cells
  int nx_ = 0, ny_ = 0, nz_ = 0;  // cells in use
  Vec3 origin_ = Vec3::Zero();    // corner of cell (0, 0, 0)
  Eigen::AlignedBox3d window_;
  // One 16-bit word per cell holds everything: while build() counts, the points in the cell (and kMarked once the
  // cell is found an obstacle); after build(), 0 for an occupied cell and kNone for a free one; after
  // computeDistanceField(), in its region, the squared distance in cells² to the nearest occupied centre (exact
  // integers, saturating at kFar), kNone where no occupied cell is in reach. Occupied ⇔ 0 at every stage after
  // build(). Two bytes a cell instead of six (a count, an occupancy flag and a float distance).
  static constexpr std::uint16_t kNone = 0xFFFF, kFar = 0xFFFE, kMarked = 0x8000, kCountMax = 255;
  bool occupied(std::size_t n) const { return cells_[n] == 0; }
  std::vector<std::uint16_t> cells_;
  std::vector<unsigned char> blocks_;  // per 4x4x4 block: any cell occupied
  bool field_ready_ = false;
  int lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};  // cells of the distance field, inclusive
  std::vector<double> line_f_, line_z_;        // 1-D transform scratch
  std::vector<int> line_v_;
  LocalGridStats stats_;
};

}  // namespace omnitopo::planner
