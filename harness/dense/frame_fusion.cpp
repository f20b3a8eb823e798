#include "harness/dense/frame_fusion.h"

#include <cmath>

namespace omnitopo::dense {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

Status SensorLayout::validate() const {
  if (!(azimuth_step_deg > 0.0 && azimuth_step_deg <= 360.0)) return Error{"must be in (0, 360]", "azimuth_step_deg"};
  if (!(elevation_min_deg >= -90.0 && elevation_max_deg <= 90.0 && elevation_min_deg <= elevation_max_deg))
    return Error{"need -90 <= min <= max <= 90", "elevation_min_deg"};
  if (!(elevation_step_deg > 0.0)) return Error{"must be positive", "elevation_step_deg"};
  if (!(std::isfinite(d_max) && d_max > 0.0)) return Error{"must be positive", "d_max"};
  return Ok{};
}

FrameFusion::FrameFusion(const SensorLayout& layout) : layout_(layout) {
  n_az_ = static_cast<int>(std::lround(360.0 / layout.azimuth_step_deg));
  n_el_ =
      static_cast<int>(std::lround((layout.elevation_max_deg - layout.elevation_min_deg) / layout.elevation_step_deg)) +
      1;
  for (int a = 0; a < n_az_; ++a)
    for (int e = 0; e < n_el_; ++e) {
      const double az = a * layout.azimuth_step_deg * kDeg;
      const double el = (layout.elevation_min_deg + e * layout.elevation_step_deg) * kDeg;
      dirs_B_.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
  range_.assign(dirs_B_.size(), -1.0f);
}

CellBox FrameFusion::fuse(OccupancyGrid& grid, const Frame& frame) {
  const Vec3 o = frame.T_W_B.translation();
  const Eigen::Matrix3d R = frame.T_W_B.linear();
  std::fill(range_.begin(), range_.end(), -1.0f);
  grid.beginFrame();
  for (const Point3f& p : frame.points_B) {
    const Vec3 p_B = p.cast<double>();
    const double r = p_B.norm();
    if (!(r > 0.0) || !std::isfinite(r)) continue;
    grid.addRay(o, o + R * p_B, true);
    // The ray this return belongs to (returns lie on the sensor's ray directions).
    double az = std::atan2(p_B.y(), p_B.x()) / kDeg;
    if (az < 0.0) az += 360.0;
    const int a = static_cast<int>(std::lround(az / layout_.azimuth_step_deg)) % n_az_;
    const double el = std::asin(std::clamp(p_B.z() / r, -1.0, 1.0)) / kDeg;
    const auto e = static_cast<int>(std::lround((el - layout_.elevation_min_deg) / layout_.elevation_step_deg));
    if (e >= 0 && e < n_el_) range_[static_cast<std::size_t>(a * n_el_ + e)] = static_cast<float>(r);
  }
  for (int a = 0; a < n_az_; ++a)
    for (int e = 0; e < n_el_; ++e) {
      const std::size_t k = static_cast<std::size_t>(a * n_el_ + e);
      if (range_[k] >= 0.0f) continue;
      double reach = layout_.d_max;
      auto neighbour = [&](int na, int ne) {
        if (ne < 0 || ne >= n_el_) return;
        const float r = range_[static_cast<std::size_t>(((na + n_az_) % n_az_) * n_el_ + ne)];
        if (r >= 0.0f) reach = std::min(reach, static_cast<double>(r));
      };
      neighbour(a - 1, e);
      neighbour(a + 1, e);
      neighbour(a, e - 1);
      neighbour(a, e + 1);
      if (reach < layout_.d_max) reach -= grid.resolution();  // stop a cell short of the neighbours' surface
      if (reach > 0.0) grid.addRay(o, o + R * (reach * dirs_B_[k]), false);
    }
  return grid.endFrame();
}

std::size_t FrameFusion::bytes() const noexcept {
  return dirs_B_.capacity() * sizeof(Vec3) + range_.capacity() * sizeof(float);
}

}  // namespace omnitopo::dense
