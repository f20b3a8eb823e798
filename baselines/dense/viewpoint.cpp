#include "omnitopo/baselines/dense/viewpoint.h"

#include <cmath>

namespace omnitopo::dense {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

Status ViewpointConfig::validate() const {
  if (!(std::isfinite(r_min) && r_min >= 0.0)) return Error{"need 0 <= r_min <= r_max", "dense.viewpoint.r_min"};
  if (!(std::isfinite(r_max) && r_max >= r_min)) return Error{"need 0 <= r_min <= r_max", "dense.viewpoint.r_max"};
  if (!(r_step > 0.0 && std::isfinite(r_step))) return Error{"must be positive", "dense.viewpoint.r_step"};
  if (!(angle_step_deg > 0.0 && angle_step_deg <= 360.0))
    return Error{"must be in (0, 360]", "dense.viewpoint.angle_step_deg"};
  if (sample_cells < 1) return Error{"must be at least 1", "dense.viewpoint.sample_cells"};
  if (!(min_visible_fraction > 0.0 && min_visible_fraction <= 1.0))
    return Error{"must be in (0, 1]", "dense.viewpoint.min_visible_fraction"};
  return Ok{};
}

bool sees(const OccupancyGrid& grid, const SensorLayout& sensor, const Vec3& p, const Vec3& q) {
  const Vec3 d = q - p;
  const double r = d.norm();
  if (r > sensor.d_max) return false;
  const double el = std::atan2(d.z(), d.head<2>().norm()) / kDeg;
  if (el < sensor.elevation_min_deg || el > sensor.elevation_max_deg) return false;
  const Cell target = grid.cellOf(q);
  bool clear = true;
  traverseSegment(grid.origin(), grid.resolution(), grid.dims(), p, q, [&](const Cell& c) {
    if (!clear || c == target) return;
    const std::size_t i = grid.index(c);
    if (!grid.observed(i) || grid.mayBeOccupied(i)) clear = false;
  });
  return clear;
}

std::optional<Viewpoint> chooseViewpoint(const OccupancyGrid& grid, const NavSlice& slice,
                                         const FrontierCluster& cluster, const SensorLayout& sensor,
                                         const ViewpointConfig& cfg) {
  std::vector<Vec3> sample;
  const std::size_t n = cluster.cells.size();
  const std::size_t stride = std::max<std::size_t>(1, n / cfg.sample_cells);
  for (std::size_t k = 0; k < n && sample.size() < cfg.sample_cells; k += stride)
    sample.push_back(grid.cellCenter(grid.cellAt(cluster.cells[k])));
  const auto needed =
      static_cast<std::size_t>(std::ceil(cfg.min_visible_fraction * static_cast<double>(sample.size())));
  std::optional<Viewpoint> best;
  const int n_angles = std::max(1, static_cast<int>(std::lround(360.0 / cfg.angle_step_deg)));
  for (double r = cfg.r_min; r <= cfg.r_max + 1e-9; r += cfg.r_step)
    for (int a = 0; a < (r == 0.0 ? 1 : n_angles); ++a) {
      const double phi = a * 2.0 * 3.14159265358979323846 / n_angles;
      const Vec3 p(cluster.centroid.x() + r * std::cos(phi), cluster.centroid.y() + r * std::sin(phi), slice.z());
      const Column c = slice.columnOf(p);
      if (!slice.traversable(c)) continue;
      const Vec3 at = slice.centre(c);
      std::size_t visible = 0;
      for (const Vec3& q : sample) visible += sees(grid, sensor, at, q) ? 1 : 0;
      if (visible < std::max<std::size_t>(1, needed)) continue;
      if (!best || visible > best->visible) best = Viewpoint{at, c, visible};  // rings go outward: ties keep the nearer
    }
  return best;
}

}  // namespace omnitopo::dense
