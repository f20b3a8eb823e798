#include "omnitopo/baselines/dense/frame_fusion.h"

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
  if (!(std::isfinite(range_noise_k) && range_noise_k >= 0.0)) return Error{"must be >= 0", "range_noise_k"};
  if (!(std::isfinite(free_margin_sigmas) && free_margin_sigmas >= 0.0))
    return Error{"must be >= 0", "free_margin_sigmas"};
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

double FrameFusion::margin(double range) const {
  return layout_.free_margin_sigmas * layout_.range_noise_k * range * range;
}

CellBox FrameFusion::fuse(OccupancyGrid& grid, const Frame& frame) {
  const Vec3 o = frame.T_W_B.translation();
  const Eigen::Matrix3d R = frame.T_W_B.linear();
  std::fill(range_.begin(), range_.end(), -1.0f);
  grid.beginFrame();
  auto slot = [&](int a, int e) { return static_cast<std::size_t>(((a + n_az_) % n_az_) * n_el_ + e); };
  for (const Point3f& p : frame.points_B) {
    const Vec3 p_B = p.cast<double>();
    const double r = p_B.norm();
    if (!(r > 0.0) || !std::isfinite(r)) continue;
    // The ray this return belongs to (returns lie on the sensor's ray directions).
    double az = std::atan2(p_B.y(), p_B.x()) / kDeg;
    if (az < 0.0) az += 360.0;
    const int a = static_cast<int>(std::lround(az / layout_.azimuth_step_deg)) % n_az_;
    const double el = std::asin(std::clamp(p_B.z() / r, -1.0, 1.0)) / kDeg;
    const auto e = static_cast<int>(std::lround((el - layout_.elevation_min_deg) / layout_.elevation_step_deg));
    if (e >= 0 && e < n_el_) {
      range_[slot(a, e)] = static_cast<float>(r);
    } else {  // outside the layout's band: fused as it is
      const Vec3 free_end = o + R * (p_B * std::max(0.0, 1.0 - margin(r) / r));
      grid.addFree(o, free_end);
      grid.addSeen(free_end, o + R * p_B);
      grid.addHit(o + R * p_B);
    }
  }
  // Speckle filter: a return no returned neighbour agrees with is dropped (marked -2).
  for (int a = 0; a < n_az_; ++a)
    for (int e = 0; e < n_el_; ++e) {
      const float r = range_[slot(a, e)];
      if (r < 0.0f) continue;
      const double tol = std::max(0.3, 1.5 * margin(r));
      int returned = 0, agreeing = 0;
      for (const auto& [da, de] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
        if (e + de < 0 || e + de >= n_el_) continue;
        const float rn = range_[slot(a + da, e + de)];
        if (rn < 0.0f) continue;  // no return, or dropped already
        ++returned;
        agreeing += std::abs(rn - r) <= tol ? 1 : 0;
      }
      if (returned >= 2 && agreeing == 0) range_[slot(a, e)] = -2.0f;
    }
  for (int a = 0; a < n_az_; ++a)
    for (int e = 0; e < n_el_; ++e) {
      const Vec3 d_W = R * dirs_B_[slot(a, e)];
      const float r = range_[slot(a, e)];
      if (r >= 0.0f) {
        const double free = std::max(0.0, r - margin(r));
        if (free > 0.0) grid.addFree(o, o + free * d_W);
        grid.addSeen(o + free * d_W, o + static_cast<double>(r) * d_W);
        grid.addHit(o + static_cast<double>(r) * d_W);
        continue;
      }
      double reach = layout_.d_max;
      bool capped = false;
      for (const auto& [da, de] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
        if (e + de < 0 || e + de >= n_el_) continue;
        const float rn = range_[slot(a + da, e + de)];
        if (rn >= 0.0f && rn < reach) {
          reach = rn;
          capped = true;
        }
      }
      // A cell short of the neighbours' surface, and the noise margin of that range.
      const double free = std::max(0.0, reach - margin(reach) - (capped ? grid.resolution() : 0.0));
      if (free > 0.0) grid.addFree(o, o + free * d_W);
      if (capped) grid.addSeen(o + free * d_W, o + reach * d_W);
    }
  return grid.endFrame();
}

std::size_t FrameFusion::bytes() const noexcept {
  return dirs_B_.capacity() * sizeof(Vec3) + range_.capacity() * sizeof(float);
}

}  // namespace omnitopo::dense
