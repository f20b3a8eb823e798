#pragma once
// The dense baseline's map (FUEL style): a uniform 3D occupancy grid over the whole exploration box, one signed
// byte of quantised log-odds per cell, fused by ray casting (3D DDA) every frame. Within a frame each cell is
// updated once, a hit winning over misses (FUEL's rule), so a cell's evidence does not depend on how many rays
// of one frame crossed it.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "omnitopo/baselines/dense/bitset.h"
#include "omnitopo/baselines/dense/ray_cast.h"
#include "omnitopo/core/result.h"
#include "omnitopo/core/topo_graph.h"

namespace omnitopo::dense {

/// What a cell is known to be. Unknown: never observed, or evidence between the free and occupied thresholds.
enum class CellState : std::uint8_t { Unknown, Free, Occupied };

/// Occupancy model; probabilities as FUEL's sdf_map uses them, plus a free threshold (see p_free).
struct GridConfig {
  double resolution = 0.1;  ///< cell edge, metres
  double p_hit = 0.65;      ///< inverse sensor model for the cell a return falls in
  double p_miss = 0.35;     ///< ... for a cell a ray passes through
  double p_min = 0.12;      ///< clamping, so that a cell can change its mind
  double p_max = 0.90;
  double p_occupied = 0.80;  ///< at or above: Occupied (three hits)
  /// At or below: Free (two misses). One miss is not enough, so that a single outlier ray through a wall does
  /// not open free space behind it.
  double p_free = 0.30;
  std::size_t max_cells = 200'000'000;  ///< a larger grid is refused (one byte and a few bits per cell)
  Status validate() const;
};

/// An inclusive box of cells; empty when min > max on some axis.
struct CellBox {
  Cell min = Cell::Constant(1);
  Cell max = Cell::Zero();
  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Cell& c) {
    if (empty()) {
      min = max = c;
    } else {
      min = min.cwiseMin(c);
      max = max.cwiseMax(c);
    }
  }
};

/// The grid. Frames are fused with beginFrame(), addRay() per ray, endFrame().
class OccupancyGrid {
 public:
  /// A grid whose cells cover `bounds` (rounded up to whole cells), every cell unobserved.
  static Result<OccupancyGrid> create(const Box& bounds, const GridConfig& cfg);

  const GridConfig& config() const noexcept { return cfg_; }
  double resolution() const noexcept { return cfg_.resolution; }
  /// World position of the grid's minimum corner, metres.
  const Vec3& origin() const noexcept { return origin_; }
  const Cell& dims() const noexcept { return dims_; }
  std::size_t cellCount() const noexcept { return logodds_.size(); }
  bool inGrid(const Cell& c) const noexcept { return (c.array() >= 0).all() && (c.array() < dims_.array()).all(); }
  Cell cellOf(const Vec3& p) const noexcept;
  Vec3 cellCenter(const Cell& c) const noexcept;
  std::size_t index(const Cell& c) const noexcept {
    return static_cast<std::size_t>(c.x()) +
           static_cast<std::size_t>(dims_.x()) *
               (static_cast<std::size_t>(c.y()) +
                static_cast<std::size_t>(dims_.y()) * static_cast<std::size_t>(c.z()));
  }
  Cell cellAt(std::size_t i) const noexcept;

  /// The cell was updated at least once.
  bool observed(std::size_t i) const noexcept { return logodds_[i] != kUnobserved; }
  /// How many cells have been observed (it never decreases).
  std::size_t observedCount() const noexcept { return observed_count_; }
  CellState state(std::size_t i) const noexcept;
  /// Observed with more hits than misses: treated as an obstacle for safety even before it is Occupied.
  bool mayBeOccupied(std::size_t i) const noexcept { return observed(i) && logodds_[i] > 0; }
  /// Quantised log-odds (units of kLogOddsUnit); kUnobserved when never updated.
  std::int8_t logOdds(std::size_t i) const noexcept { return logodds_[i]; }

  void beginFrame();
  /// Every cell the segment from -> to (world, metres) passes through gets a miss this frame; parts outside the
  /// grid are ignored.
  void addFree(const Vec3& from, const Vec3& to);
  /// Every unobserved cell along from -> to becomes observed with even evidence (Unknown, but no longer a
  /// frontier's unknown side): the band a return's range noise leaves undecided in front of a surface.
  void addSeen(const Vec3& from, const Vec3& to);
  /// The cell containing p gets a hit this frame (winning over misses); nothing when p is outside the grid.
  void addHit(const Vec3& p);
  /// Applies the frame's updates; returns the box of cells it changed the evidence of.
  CellBox endFrame();

  /// Bytes held (capacity): log-odds, per-frame scratch bits and touched list.
  std::size_t bytes() const noexcept;

  static constexpr std::int8_t kUnobserved = -128;
  static constexpr double kLogOddsUnit = 0.02;

 private:
  OccupancyGrid() = default;
  void touch(std::size_t i, bool hit);

  GridConfig cfg_;
  Vec3 origin_ = Vec3::Zero();
  Cell dims_ = Cell::Zero();
  std::vector<std::int8_t> logodds_;
  std::size_t observed_count_ = 0;
  std::int8_t hit_q_ = 0, miss_q_ = 0, min_q_ = 0, max_q_ = 0, occ_q_ = 0, free_q_ = 0;
  Bitset touched_, hit_;  // this frame's cells
  std::vector<std::uint32_t> touched_list_;
  CellBox frame_box_;
};

}  // namespace omnitopo::dense
