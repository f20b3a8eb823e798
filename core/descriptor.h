#pragma once
// The depth descriptor (paper eq. 1): minimum horizontal range per fan sector of one frame, in the virtual
// frame C (origin at the body, axes parallel to the world). Spec: spec/core.md, DESC-1 .. DESC-7.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"

namespace omnitopo {

/// Points nearer than this horizontally (metres) have no usable bearing, whatever min_range says (DESC-4).
inline constexpr double kMinBearingRange = 1e-6;
/// Largest DescriptorConfig::min_support.
inline constexpr int kMaxSupport = 8;

/// Parameters of the descriptor; validate() before use.
struct DescriptorConfig {
  double sector_deg = 2.0;  ///< θ, degrees per sector; must divide 360 (n = 360/θ sectors)
  double height = 0.6;      ///< h, metres: points with |p_z| < h/2 in C are kept
  double d_max = 5.0;       ///< metres, in [0.01, 10^4]: points with ‖p‖ < d_max are kept; empty sectors hold it
  double min_range = 0.01;  ///< metres: points with horizontal range ≤ this have no usable bearing (DESC-4)
  /// k: a sector's entry is the nearest range that k of its points support (1 = the paper's minimum). k = 2
  /// ignores a lone outlier, which stereo depth produces and which, as a minimum, would put an obstacle at the
  /// drone. For k ≥ 2 the supporting points must agree: the k nearest of a run of ranges within
  /// support_abs + support_rel·r of the first (DESC-3), so two scattered outliers in an empty sector do not count.
  int min_support = 2;
  double support_abs = 0.1;  ///< metres, ≥ 0: the agreement band's fixed part
  double support_rel = 0.1;  ///< ≥ 0: its part proportional to the range (stereo error grows with range)

  /// The number of ranges per sector the support rule looks at (2k for k ≥ 2, else 1).
  int supportDepth() const { return min_support >= 2 ? 2 * min_support : 1; }

  /// The number of sectors n = 360/θ; meaningful only when validate() succeeds.
  int sectorCount() const;
  /// An Error naming the first bad field, or Ok.
  Status validate() const;
};

/// What happened to the points of one frame (DESC-5: every point is counted exactly once).
struct DescriptorStats {
  std::size_t binned = 0;         ///< points that entered a sector
  std::size_t non_finite = 0;     ///< NaN or Inf coordinates: rejected, never binned
  std::size_t out_of_height = 0;  ///< |p_z| ≥ h/2
  std::size_t out_of_range = 0;   ///< ‖p‖ ≥ d_max
  std::size_t too_close = 0;      ///< horizontal range ≤ max(min_range, kMinBearingRange)
  /// Sum of all counts; equals the input size.
  std::size_t total() const { return binned + non_finite + out_of_height + out_of_range + too_close; }
};

/// n sector ranges in metres, each in (0, d_max] (DESC-3). Sector j covers bearings [j·θ, (j+1)·θ) (DESC-1).
class Descriptor {
 public:
  /// An empty descriptor (no sectors); used for frontier nodes, which hold none.
  Descriptor() = default;
  /// A descriptor from explicit ranges; Error on n = 0, d_max ≤ 0, or any entry outside (0, d_max].
  static Result<Descriptor> fromRanges(std::vector<float> ranges, float d_max);

  /// Number of sectors n (0 for an empty descriptor).
  int size() const { return static_cast<int>(ranges_.size()); }
  /// True for the empty descriptor (no sectors).
  bool empty() const { return ranges_.empty(); }
  /// Range of sector j in metres, 0 ≤ j < size().
  float operator[](int j) const;
  /// The ranges, sector 0 first.
  const std::vector<float>& ranges() const { return ranges_; }
  /// d_max in metres: the value of an empty sector.
  float dMax() const { return d_max_; }
  /// True when sector j saw nothing (holds d_max).
  bool isEmptySector(int j) const { return (*this)[j] >= d_max_; }
  /// Sector width in radians, 2π/n.
  double sectorWidthRad() const;
  /// Bytes held (capacity).
  std::size_t bytes() const { return ranges_.capacity() * sizeof(float); }
  /// DESC-3: every entry finite and in (0, d_max].
  bool entriesInRange() const;

  /// Same d_max and the same ranges, bit for bit.
  bool operator==(const Descriptor& other) const = default;

 private:
  Descriptor(std::vector<float> ranges, float d_max) : ranges_(std::move(ranges)), d_max_(d_max) {}
  friend struct DescriptorBuilder;
  std::vector<float> ranges_;
  float d_max_ = 0.0f;
};

/// A descriptor and the fate of every input point.
struct DescriptorResult {
  Descriptor descriptor;  ///< n = sectorCount() entries in (0, d_max]
  DescriptorStats stats;  ///< the fate of every input point; stats.total() is the input size (DESC-5)
};

/// DESC-1: the sector of bearing atan2(y, x), wrapped to [0, 2π), for n sectors; (x, y) ≠ (0, 0).
int sectorOf(double x, double y, int n);

/// The point p_B rotated into the virtual frame C: p_C = R_W_B · p_B, in double, with this exact arithmetic
/// everywhere it is needed (the fast descriptor and its references agree bit for bit, DESC-6).
inline Eigen::Vector3d toVirtualFrame(const Eigen::Matrix3d& R_W_B, const Point3f& p_B) {
  const double x = p_B.x(), y = p_B.y(), z = p_B.z();
  return {R_W_B(0, 0) * x + R_W_B(0, 1) * y + R_W_B(0, 2) * z, R_W_B(1, 0) * x + R_W_B(1, 1) * y + R_W_B(1, 2) * z,
          R_W_B(2, 0) * x + R_W_B(2, 1) * y + R_W_B(2, 2) * z};
}

/// DESC-3's rule on one sector: its entry from the supportDepth() smallest squared horizontal ranges of its points,
/// ascending, +inf where the sector has fewer points.
float supportedRange(std::span<const double> nearest_sq, const DescriptorConfig& cfg);

/// The descriptor of one frame (paper eq. 1). R_W_B is the body's attitude; points are in the body frame.
/// Error only for an invalid config (the field, DESC-7) or an R_W_B that is not a rotation ("frame.T_W_B",
/// DESC-6); bad points are counted in stats (DESC-4, DESC-5).
Result<DescriptorResult> makeDescriptor(const std::vector<Point3f>& points_B, const Eigen::Matrix3d& R_W_B,
                                        const DescriptorConfig& cfg);

}  // namespace omnitopo
