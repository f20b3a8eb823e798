#pragma once
// The reference timing of the front-end path that seeds and guides the optimiser: a trapezoidal speed profile
// (accelerate from the start speed, cruise, decelerate to the end speed) along the polyline, stretched to a
// minimum duration.

#include <vector>

#include "omnitopo/core/frame.h"

namespace omnitopo::planner {

/// Arc length along a polyline as a function of time.
class ReferenceTiming {
 public:
  /// path ≥ 2 points; v_start, v_cruise, accel > 0 in m/s, m/s²; end at rest or at the cruise speed (if reachable);
  /// the profile is stretched to last at least min_duration_s and then scaled by time_scale ≥ 1.
  ReferenceTiming(const std::vector<Vec3>& path, double v_start, double v_cruise, double accel, bool end_at_rest,
                  double min_duration_s, double time_scale);
  /// Seconds.
  double duration() const { return duration_; }
  /// The point of the path at time t (clamped to [0, duration()]).
  Vec3 at(double t) const;

 private:
  double distance(double t_profile) const;
  std::vector<Vec3> path_;
  std::vector<double> cumulative_;  // arc length at each vertex
  double v_s_ = 0, v_p_ = 0, v_e_ = 0, a1_ = 1, a3_ = 1, t1_ = 0, t2_ = 0, t3_ = 0;
  double duration_ = 0, stretch_ = 1;  // profile time = t * stretch_
};

}  // namespace omnitopo::planner
