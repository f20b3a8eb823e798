#pragma once
// The naive reference descriptor the fast one is checked against: for every sector, a full pass over the
// points with std::atan2. Slow and obviously right.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "omnitopo/core/descriptor.h"

namespace omnitopo::testing {

// DESC-3 read from the whole sorted list of a sector's squared ranges: the k-th of the first run of k agreeing
// ranges among the 2k nearest (k ≥ 2); the k-th nearest when the 2k nearest exist but none agree; d_max otherwise.
inline float supportedReference(const std::vector<double>& sorted_sq, const DescriptorConfig& cfg) {
  const auto k = static_cast<std::size_t>(cfg.min_support);
  const auto d_max = static_cast<float>(cfg.d_max);
  if (sorted_sq.size() < k) return d_max;
  if (k == 1) return static_cast<float>(std::sqrt(sorted_sq[0]));
  const std::size_t depth = 2 * k;
  for (std::size_t i = 0; i + k <= std::min(depth, sorted_sq.size()); ++i) {
    const double first = std::sqrt(sorted_sq[i]);
    if (std::sqrt(sorted_sq[i + k - 1]) - first <= cfg.support_abs + cfg.support_rel * first)
      return static_cast<float>(std::sqrt(sorted_sq[i + k - 1]));
  }
  return sorted_sq.size() >= depth ? static_cast<float>(std::sqrt(sorted_sq[k - 1])) : d_max;
}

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
    out[static_cast<std::size_t>(j)] = supportedReference(found, cfg);
  }
  return out;
}

}  // namespace omnitopo::testing
