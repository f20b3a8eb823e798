#include "omnitopo/core/descriptor.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "omnitopo/core/sector_math.h"

namespace omnitopo {

int DescriptorConfig::sectorCount() const { return static_cast<int>(std::lround(360.0 / sector_deg)); }

Status DescriptorConfig::validate() const {
  if (!std::isfinite(sector_deg) || sector_deg <= 0.0 || sector_deg > 180.0)
    return Error{"must be a finite angle in (0, 180] degrees, got " + std::to_string(sector_deg),
                 "descriptor.sector_deg"};
  const double n = 360.0 / sector_deg;
  if (std::abs(n - std::round(n)) > 1e-9 * n)
    return Error{std::to_string(sector_deg) + " does not divide 360", "descriptor.sector_deg"};
  if (n > 1e5) return Error{"more than 100000 sectors", "descriptor.sector_deg"};
  if (!std::isfinite(height) || height <= 0.0)
    return Error{"must be finite and positive, got " + std::to_string(height), "descriptor.height"};
  if (!std::isfinite(d_max) || d_max < 0.01 || d_max > 1e4)
    return Error{"must be in [0.01, 10000] metres, got " + std::to_string(d_max), "descriptor.d_max"};
  if (!std::isfinite(min_range) || min_range < 0.0 || min_range >= d_max)
    return Error{"must be in [0, d_max), got " + std::to_string(min_range), "descriptor.min_range"};
  if (min_support < 1 || min_support > kMaxSupport)
    return Error{"must be in [1, " + std::to_string(kMaxSupport) + "], got " + std::to_string(min_support),
                 "descriptor.min_support"};
  if (!std::isfinite(support_abs) || support_abs < 0.0)
    return Error{"must be finite and ≥ 0, got " + std::to_string(support_abs), "descriptor.support_abs"};
  if (!std::isfinite(support_rel) || support_rel < 0.0)
    return Error{"must be finite and ≥ 0, got " + std::to_string(support_rel), "descriptor.support_rel"};
  return Ok{};
}

float supportedRange(std::span<const double> nearest_sq, const DescriptorConfig& cfg) {
  const auto k = static_cast<std::size_t>(cfg.min_support);
  const auto d_max_f = static_cast<float>(cfg.d_max);
  if (nearest_sq.size() < k || nearest_sq[k - 1] == std::numeric_limits<double>::infinity()) return d_max_f;
  if (k == 1) return static_cast<float>(std::sqrt(nearest_sq[0]));
  for (std::size_t i = 0; i + k <= nearest_sq.size(); ++i) {
    const double last = nearest_sq[i + k - 1];
    if (last == std::numeric_limits<double>::infinity()) break;
    const double first = std::sqrt(nearest_sq[i]);
    if (std::sqrt(last) - first <= cfg.support_abs + cfg.support_rel * first)
      return static_cast<float>(std::sqrt(nearest_sq[i + k - 1]));
  }
  // No k agreeing ranges: scattered returns only (outliers) unless the sector is full of them, when the k-th
  // nearest stands, as without the agreement rule.
  const double deepest = nearest_sq.back();
  return deepest == std::numeric_limits<double>::infinity() ? d_max_f
                                                            : static_cast<float>(std::sqrt(nearest_sq[k - 1]));
}

Result<Descriptor> Descriptor::fromRanges(std::vector<float> ranges, float d_max) {
  if (ranges.empty()) return Error{"a descriptor needs at least one sector", "descriptor"};
  if (!std::isfinite(d_max) || d_max <= 0.0f) return Error{"d_max must be finite and positive", "descriptor.d_max"};
  for (std::size_t j = 0; j < ranges.size(); ++j) {
    const float d = ranges[j];
    if (!std::isfinite(d) || d <= 0.0f || d > d_max)
      return Error{"entry " + std::to_string(d) + " is outside (0, d_max = " + std::to_string(d_max) + "]",
                   "descriptor[" + std::to_string(j) + "]"};
  }
  Descriptor out(std::move(ranges), d_max);
  OMNITOPO_ENSURES("DESC-3", out.entriesInRange());
  return out;
}

float Descriptor::operator[](int j) const {
  OMNITOPO_EXPECTS("DESC-1", j >= 0 && j < size());
  return ranges_[static_cast<std::size_t>(j)];
}

double Descriptor::sectorWidthRad() const { return 2.0 * std::numbers::pi / size(); }

bool Descriptor::entriesInRange() const {
  for (float d : ranges_)
    if (!std::isfinite(d) || d <= 0.0f || d > d_max_) return false;
  return true;
}

int sectorOf(double x, double y, int n) {
  OMNITOPO_EXPECTS("DESC-1", n > 0 && (x != 0.0 || y != 0.0));
  return sector_math::exactSector(x, y, n);
}

// Builds descriptors without exposing a raw constructor to users.
struct DescriptorBuilder {
  static Descriptor make(std::vector<float> ranges, float d_max) { return Descriptor(std::move(ranges), d_max); }
};

Result<DescriptorResult> makeDescriptor(const std::vector<Point3f>& points_B, const Eigen::Matrix3d& R_W_B,
                                        const DescriptorConfig& cfg) {
  if (Status s = cfg.validate(); !s) return s.error();
  if (!R_W_B.allFinite() || (R_W_B.transpose() * R_W_B - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      R_W_B.determinant() < 0.0)
    return Error{"attitude is not a rotation (finite, orthonormal, det +1)", "frame.T_W_B"};

  const int n = cfg.sectorCount();
  OMNITOPO_ENSURES("DESC-7", n >= 1 && std::abs(n * cfg.sector_deg - 360.0) <= 1e-6);
  const sector_math::FastSector fast(n);
  const double half_h = 0.5 * cfg.height;
  const double d_max_sq = cfg.d_max * cfg.d_max;
  const double min_sq = std::max(cfg.min_range, kMinBearingRange) * std::max(cfg.min_range, kMinBearingRange);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto k = static_cast<std::size_t>(cfg.supportDepth());
  // The supportDepth() smallest squared ranges of each sector, ascending.
  std::vector<double> smallest(static_cast<std::size_t>(n) * k, kInf);

  DescriptorStats st;
  for (const Point3f& p_B : points_B) {
    if (!p_B.allFinite()) {
      ++st.non_finite;
      continue;
    }
    const Eigen::Vector3d p = toVirtualFrame(R_W_B, p_B);
    if (!(std::abs(p.z()) < half_h)) {
      ++st.out_of_height;
      continue;
    }
    const double r_sq = p.x() * p.x() + p.y() * p.y();
    if (!(r_sq + p.z() * p.z() < d_max_sq)) {
      ++st.out_of_range;
      continue;
    }
    if (!(r_sq > min_sq)) {
      ++st.too_close;
      continue;
    }
    const int j = fast.sector(p.x(), p.y());
#ifdef OMNITOPO_CHECKED
    OMNITOPO_ENSURES("DESC-2", j == sector_math::exactSector(p.x(), p.y(), n));
    OMNITOPO_ENSURES("DESC-4",
                     p.allFinite() && std::abs(p.z()) < half_h && p.squaredNorm() < d_max_sq && r_sq > min_sq);
    OMNITOPO_ENSURES("DESC-6", (p - R_W_B * p_B.cast<double>()).norm() <= 1e-9 * (1.0 + p.norm()));
#endif
    double* s = smallest.data() + static_cast<std::size_t>(j) * k;
    if (r_sq < s[k - 1]) {
      std::size_t i = k - 1;
      for (; i > 0 && s[i - 1] > r_sq; --i) s[i] = s[i - 1];
      s[i] = r_sq;
    }
    ++st.binned;
  }

  const auto d_max_f = static_cast<float>(cfg.d_max);
  std::vector<float> ranges(static_cast<std::size_t>(n));
  for (std::size_t j = 0; j < ranges.size(); ++j) {
    ranges[j] = supportedRange(std::span<const double>(smallest.data() + j * k, k), cfg);
  }

  DescriptorResult out{DescriptorBuilder::make(std::move(ranges), d_max_f), st};
  OMNITOPO_ENSURES("DESC-3", out.descriptor.entriesInRange());
  OMNITOPO_ENSURES("DESC-5", st.total() == points_B.size());
  return out;
}

}  // namespace omnitopo
