#pragma once
// A depth frame into the occupancy grid. The sensor returns points only; a ray without a return (nothing within
// d_max, or a dropout) is known from the sensor's ray layout, as a depth camera's invalid pixel is known from its
// image. Like FUEL's max-range rule, such a ray is free up to d_max, but no farther than the nearest return
// among its four neighbouring rays: a lone dropout in front of a wall does not open free space behind it.

#include <cstddef>
#include <vector>

#include "core/frame.h"
#include "core/result.h"
#include "harness/dense/occupancy_grid.h"

namespace omnitopo::dense {

/// The sensor's ray grid (full azimuth, an elevation band) and range limits, body frame.
struct SensorLayout {
  double azimuth_step_deg = 2.0;
  double elevation_min_deg = -60.0;
  double elevation_max_deg = 60.0;
  double elevation_step_deg = 2.0;
  double d_max = 5.0;  ///< metres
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
  std::vector<Vec3> dirs_B_;  // unit ray directions, azimuth-major
  std::vector<float> range_;  // this frame's return per ray, metres; < 0: none
};

}  // namespace omnitopo::dense
