#pragma once
// Frontier candidates from one descriptor (paper eqs. 2-3): traversable angular intervals, split when wide,
// optionally filtered by the previous waypoint's heading, then placed in the world. Spec: FRONT-1 .. FRONT-8.

#include <cstddef>
#include <optional>
#include <vector>

#include "omnitopo/core/descriptor.h"
#include "omnitopo/core/visibility.h"

namespace omnitopo {

/// Why an interval is traversable.
enum class IntervalKind {
  Empty,          ///< a run of empty sectors (d = d_max) wider than φ_d
  Discontinuity,  ///< two neighbouring sectors whose depths differ by more than τ_d
};

/// Sectors left..right counter-clockwise, both included; right < left when the interval wraps through 0.
struct Interval {
  int left = 0;                             ///< first sector, counter-clockwise, in [0, n)
  int right = 0;                            ///< last sector, in [0, n); left - 1 (mod n) for the full circle
  IntervalKind kind = IntervalKind::Empty;  ///< why it is traversable
  /// Same sectors and kind.
  bool operator==(const Interval&) const = default;
};

/// Number of sectors of an interval among n.
int intervalWidth(const Interval& iv, int n);
/// True when sector s lies in the interval (wrap-aware).
bool intervalContains(const Interval& iv, int s, int n);

/// The paper's heading filter, or none (the redundancy filter then removes what was seen, no more).
enum class HeadingRule { Off, DropContaining };
/// Where a candidate goes: the paper's midpoint of the boundary points, or that midpoint moved into free space.
enum class Placement { Midpoint, Clearance };

/// Parameters of candidate generation; validate() before use.
struct FrontierConfig {
  double phi_d_deg = 10.0;         ///< φ_d: empty runs must be wider than this, degrees
  double tau_d = 1.0;              ///< τ_d: depth jump between neighbouring sectors, metres
  double max_interval_deg = 60.0;  ///< wider intervals are split into equal sub-intervals, degrees
  /// FRONT-5; Off by default: the paper's rule drops real branches seen at an angle.
  HeadingRule heading_rule = HeadingRule::Off;
  /// FRONT-6 (Midpoint) or FRONT-7 (Clearance, the default).
  Placement placement = Placement::Clearance;
  double clearance = 0.4;       ///< Clearance: distance from the candidate to every obstacle arc, metres
  double min_distance = 0.8;    ///< Clearance: candidates nearer than this to the node are dropped, metres
  double step = 0.1;            ///< Clearance: radial search step, metres
  double max_shift_deg = 16.0;  ///< Clearance: largest bearing shift tried, degrees
  double merge_distance = 1.5;  ///< candidates of one scan nearer than this merge (0 = never), metres

  /// The paper read literally: heading filter on, midpoints, no merging.
  static FrontierConfig paperLiteral();
  /// FRONT-9: φ_d in [0, 360), τ_d > 0, max_interval_deg in (0, 360], clearance, min_distance and
  /// merge_distance ≥ 0, step in (0, 10], max_shift_deg in [0, 90], all finite; otherwise an Error whose where
  /// is "frontier.<field>".
  Status validate() const;
};

/// One candidate frontier: its interval and its position (world frame, at the node's height).
struct Candidate {
  Interval interval;         ///< the (split) interval it stands for
  Eigen::Vector2d offset_C;  ///< horizontal offset from the node, C frame (what placement computed)
  Vec3 position_W;           ///< node + offset, at the node's height
};

/// Candidates and the count of everything dropped on the way.
struct CandidateSet {
  std::vector<Interval> intervals;  ///< after splitting, before the heading filter
  /// The kept candidates, in interval order, pairwise ≥ merge_distance apart (FRONT-8).
  std::vector<Candidate> candidates;
  std::size_t dropped_heading = 0;    ///< intervals containing the previous waypoint's heading
  std::size_t dropped_placement = 0;  ///< no position with clearance and a clear line from the node
  std::size_t merged = 0;             ///< within merge_distance of an earlier candidate of this scan
};

/// FRONT-1..FRONT-3: the traversable intervals of D, unsplit, sorted by (left, kind).
std::vector<Interval> traversableIntervals(const Descriptor& D, const FrontierConfig& cfg);

/// FRONT-4: intervals wider than max_interval_deg split into the fewest near-equal parts (widths differ by ≤ 1)
/// none wider than max_interval_deg; a part is never narrower than one sector.
std::vector<Interval> splitIntervals(const std::vector<Interval>& intervals, int n, const FrontierConfig& cfg);

/// FRONT-6: the paper's eq. 2-3 midpoint of an interval's boundary points, relative to the node (C frame, z = 0).
Eigen::Vector2d midpointOf(const Descriptor& D, const Interval& iv);

/// Candidates of descriptor D taken at node_W. prev_heading_rad: bearing of the previous waypoint seen from
/// the node (C frame), if any. vis gives the corridor the Clearance placement keeps clear.
CandidateSet frontierCandidates(const Descriptor& D, const SectorGeometry& geometry, const Vec3& node_W,
                                std::optional<double> prev_heading_rad, double height, const FrontierConfig& cfg,
                                const VisibilityConfig& vis);

/// FRONT-7: the point nearest to mid (C frame, relative to the node) over bearings within ±max_shift_deg of
/// mid's and ranges ≥ min_distance, whose distance to every return's arc is ≥ clearance and whose corridor from
/// the node is Clear; nullopt when there is none (or |mid| < min_distance).
std::optional<Eigen::Vector2d> placeWithClearance(const Descriptor& D, const SectorGeometry& geometry,
                                                  const Eigen::Vector2d& mid, double height, const FrontierConfig& cfg,
                                                  const VisibilityConfig& vis);

/// FRONT-7: distance from a C-frame point to the nearest obstacle arc of D (+inf when D has no return).
double obstacleClearance(const Descriptor& D, const SectorGeometry& geometry, double px, double py);

}  // namespace omnitopo
