#pragma once
// One viewpoint per frontier cluster (FUEL's rule): candidates on rings around the cluster's centroid at the
// flight height; a candidate must be traversable, and it is scored by how many of the cluster's cells it sees
// (within d_max and the sensor's elevation band, through observed cells that are not occupied).

#include <cstddef>
#include <optional>

#include "omnitopo/baselines/dense/frame_fusion.h"
#include "omnitopo/baselines/dense/frontier_map.h"
#include "omnitopo/baselines/dense/nav_slice.h"

namespace omnitopo::dense {

/// Candidate sampling and acceptance.
struct ViewpointConfig {
  double r_min = 1.0, r_max = 3.0, r_step = 0.5;  ///< ring radii around the centroid, metres (FUEL: 1.5-2.5)
  double angle_step_deg = 20.0;                   ///< candidates per ring: 360 / angle_step_deg
  std::size_t sample_cells = 30;                  ///< cluster cells (evenly spread) a candidate is scored on
  double min_visible_fraction = 0.2;              ///< of those, it must see at least this fraction
  Status validate() const;
};

/// A chosen viewpoint.
struct Viewpoint {
  Vec3 position = Vec3::Zero();  ///< world, at the flight height
  Column column = Column::Zero();
  std::size_t visible = 0;  ///< sampled cluster cells it sees
};

/// The best candidate for the cluster (most cells seen; ties: nearer the centroid), if any is acceptable.
std::optional<Viewpoint> chooseViewpoint(const OccupancyGrid& grid, const NavSlice& slice,
                                         const FrontierCluster& cluster, const SensorLayout& sensor,
                                         const ViewpointConfig& cfg);

/// From p (world) the cell centre q is within the sensor's range and band and nothing observed as possibly
/// occupied, or unobserved, lies between them.
bool sees(const OccupancyGrid& grid, const SensorLayout& sensor, const Vec3& p, const Vec3& q);

}  // namespace omnitopo::dense
