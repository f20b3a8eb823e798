#pragma once
// What a waypoint's descriptor says about a straight line from the waypoint to a point (spec VIS-1 .. VIS-4).
// Used by the redundancy filter (is a candidate already observed?), the connectivity update (line-of-sight
// edges) and node correction (is the target behind an obstacle?).

#include <cstddef>
#include <vector>

#include "omnitopo/core/descriptor.h"
#include "omnitopo/core/result.h"

namespace omnitopo {

/// How a sight line is judged.
enum class SightRule {
  Window,    ///< the paper's literal rule: every sector within ±Δθ/2 of the bearing is deeper than the distance
  Corridor,  ///< a corridor of half-width w along the line stays clear of every sector's depth arc
};

/// Parameters of sight-line checks; validate() before use.
struct VisibilityConfig {
  /// Which rule judges a sight line (VIS-3); Corridor by default.
  SightRule rule = SightRule::Corridor;
  double window_deg = 10.0;           ///< Δθ of the Window rule, degrees, in (0, 360)
  double corridor_half_width = 0.25;  ///< w of the Corridor rule, metres (vehicle radius plus margin), ≥ 0
  /// w of node correction's check (Corridor rule): is there an obstacle on the line to the target, not "is the
  /// corridor wide enough" — a target near a wall, seen with fresh noise, must not be deleted. Metres, ≥ 0.
  double target_check_half_width = 0.05;
  /// This config with corridor_half_width = target_check_half_width (VIS-4), for "is there an obstacle" checks.
  VisibilityConfig thin() const {
    VisibilityConfig t = *this;
    t.corridor_half_width = target_check_half_width;
    return t;
  }
  /// VIS-5: window_deg in (0, 360), both half-widths in [0, 10] metres, all finite; otherwise an Error whose
  /// where is "visibility.<field>".
  Status validate() const;
};

/// The verdict on a sight line from a descriptor's origin to a target.
enum class Sight {
  Clear,              ///< the line (corridor) lies in space the descriptor saw free
  BlockedByObstacle,  ///< a sector with a real return (depth < d_max) blocks it
  BlockedByUnknown,   ///< no obstacle, but the corridor leaves the observed disc (crosses an empty sector's d_max)
  OutOfRange,         ///< horizontal distance ≥ d_max, or height offset ≥ h/2: the descriptor cannot tell
};

/// Cosines and sines of the n sector borders, shared by all sight-line checks of one graph.
class SectorGeometry {
 public:
  /// For n ≥ 1 sectors.
  explicit SectorGeometry(int n);
  /// Number of sectors n.
  int size() const { return n_; }
  /// Sector width 2π/n, radians.
  double widthRad() const { return width_; }
  /// The x component of the unit vector of border k (bearing k·2π/n), 0 ≤ k ≤ n (border n = border 0).
  double cosBorder(int k) const { return cos_[static_cast<std::size_t>(k)]; }
  /// The y component of border k's unit vector; 0 ≤ k ≤ n, as cosBorder.
  double sinBorder(int k) const { return sin_[static_cast<std::size_t>(k)]; }
  /// Bytes held by the two tables (capacities).
  std::size_t bytes() const { return (cos_.capacity() + sin_.capacity()) * sizeof(double); }

 private:
  int n_;
  double width_;
  std::vector<double> cos_, sin_;
};

/// VIS-1..VIS-3: the verdict on the horizontal line from origin_W to target_W, judged by descriptor D taken
/// at origin_W, with height band h. Precondition: D non-empty, geometry.size() == D.size().
Sight sightLine(const Descriptor& D, const SectorGeometry& geometry, const Eigen::Vector3d& origin_W,
                const Eigen::Vector3d& target_W, double height, const VisibilityConfig& cfg);

/// Distance in metres from point (px, py) to the arc of sector j at radius d (origin at 0); VIS-2's geometry.
double distanceToSectorArc(const SectorGeometry& geometry, int j, double d, double px, double py);

/// Distance in metres from the arc of sector j at radius d to the segment from (0, 0) to (tx, ty).
double arcToSegmentDistance(const SectorGeometry& geometry, int j, double d, double tx, double ty);

}  // namespace omnitopo
