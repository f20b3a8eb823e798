#pragma once
// A depth frame into the occupancy grid, with the sensor's noise model (a stereo rig's datasheet) in mind:
// - a return is a hit; the ray before it is free only up to 2 sigma of the range noise short of it, so that
//   long noisy returns do not open free space inside the surface they hit; the band between is observed but
//   undecided (no frontier grows against a surface for want of those few cells);
// - a return that agrees with none of its (at least two) returned neighbours is an outlier and treated as no
//   return (a speckle filter, as stereo pipelines have);
// - a ray without a return (nothing within d_max, a dropout, an outlier) is known from the sensor's ray layout,
//   as a depth camera's invalid pixel is known from its image. Like FUEL's max-range rule it is free up to d_max,
//   but no farther than the nearest return among its four neighbours (less the noise margin): a lone dropout in
//   front of a wall does not open free space behind it.

#include <cstddef>
#include <vector>

#include "omnitopo/baselines/dense/occupancy_grid.h"
#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"

namespace omnitopo::dense {

/// The sensor's ray grid (full azimuth, an elevation band) and range limits, body frame.
struct SensorLayout {
  double azimuth_step_deg = 2.0;
  double elevation_min_deg = -60.0;
  double elevation_max_deg = 60.0;
  double elevation_step_deg = 2.0;
  double d_max = 5.0;               ///< metres
  double range_noise_k = 0.011;     ///< 1/m: range sigma = k r² (the sensor's model; 0 for exact ranges)
  double free_margin_sigmas = 2.0;  ///< free space stops this many sigmas short of a return
  Status validate() const;
};

/// Fuses frames; keeps its range image between calls so that it allocates once.
class FrameFusion {
 public:
  explicit FrameFusion(const SensorLayout& layout);
  /// Every ray of the frame into the grid (beginFrame .. endFrame); returns the changed box.
  CellBox fuse(OccupancyGrid& grid, const Frame& frame);
  /// Bytes held (capacity).
  std::size_t bytes() const noexcept;

 private:
  SensorLayout layout_;
  int n_az_ = 0, n_el_ = 0;
  std::vector<Vec3> dirs_B_;          // unit ray directions, azimuth-major
  double margin(double range) const;  // the free-space margin short of a return at this range, metres

  std::vector<float> range_;  // this frame's return per ray, metres; < 0: none (-2: dropped as an outlier)
};

}  // namespace omnitopo::dense
