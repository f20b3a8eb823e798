#pragma once
// The naive reference descriptor the fast one is checked against: for every sector, a full pass over the
// points with std::atan2. Slow and obviously right.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/descriptor.h"

namespace omnitopo::testing {

inline std::vector<float> naiveRanges(const std::vector<Point3f>& points_B, const Eigen::Matrix3d& R_W_B,
                                      const DescriptorConfig& cfg) {
  const int n = cfg.sectorCount();
  const double w = 2.0 * std::numbers::pi / n;
  std::vector<float> out(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    std::vector<double> found;
    for (const Point3f& q : points_B) {
      if (!q.allFinite()) continue;
      const Eigen::Vector3d p = toVirtualFrame(R_W_B, q);
      if (!(std::abs(p.z()) < cfg.height / 2)) continue;
      const double r2 = p.x() * p.x() + p.y() * p.y();
      if (!(r2 + p.z() * p.z() < cfg.d_max * cfg.d_max)) continue;
      const double min_r = std::max(cfg.min_range, kMinBearingRange);
      if (!(r2 > min_r * min_r)) continue;
      double a = std::atan2(p.y(), p.x());
      if (a < 0) a += 2 * std::numbers::pi;
      int s = static_cast<int>(std::floor(a / w));
      if (s >= n) s = 0;
      if (s == j) found.push_back(r2);
    }
    std::sort(found.begin(), found.end());
    const auto k = static_cast<std::size_t>(cfg.min_support);
    out[static_cast<std::size_t>(j)] =
        found.size() < k ? static_cast<float>(cfg.d_max) : static_cast<float>(std::sqrt(found[k - 1]));
  }
  return out;
}

}  // namespace omnitopo::testing
