#include "omnitopo/planner/local/reference_timing.h"

#include <algorithm>
#include <cmath>

#include "omnitopo/core/contract.h"

namespace omnitopo::planner {

ReferenceTiming::ReferenceTiming(const std::vector<Vec3>& path, double v_start, double v_cruise, double accel,
                                 bool end_at_rest, double min_duration_s, double time_scale)
    : path_(path) {
  OMNITOPO_EXPECTS("LOCAL-5", path.size() >= 2 && v_cruise > 0.0 && accel > 0.0 && time_scale >= 1.0);
  cumulative_.push_back(0.0);
  for (std::size_t k = 1; k < path_.size(); ++k)
    cumulative_.push_back(cumulative_.back() + (path_[k] - path_[k - 1]).norm());
  const double L = cumulative_.back();
  v_s_ = std::clamp(v_start, 0.0, v_cruise);
  v_e_ = end_at_rest ? 0.0 : std::min(v_cruise, std::sqrt(v_s_ * v_s_ + 2.0 * accel * L));
  v_p_ = std::min(v_cruise, std::sqrt((2.0 * accel * L + v_s_ * v_s_ + v_e_ * v_e_) / 2.0));
  a1_ = a3_ = accel;
  if (v_p_ < v_s_) {  // too fast to stop in L at accel: brake harder in the reference
    v_p_ = v_s_;
    a3_ = L > 0.0 ? std::max(accel, (v_s_ * v_s_ - v_e_ * v_e_) / (2.0 * L)) : accel;
  }
  const double d1 = (v_p_ * v_p_ - v_s_ * v_s_) / (2.0 * a1_), d3 = (v_p_ * v_p_ - v_e_ * v_e_) / (2.0 * a3_);
  t1_ = (v_p_ - v_s_) / a1_;
  t2_ = v_p_ > 0.0 ? std::max(0.0, L - d1 - d3) / v_p_ : 0.0;
  t3_ = (v_p_ - v_e_) / a3_;
  const double profile = t1_ + t2_ + t3_;
  duration_ = std::max(profile, min_duration_s) * time_scale;
  stretch_ = duration_ > 0.0 ? profile / duration_ : 0.0;
}

double ReferenceTiming::distance(double t) const {
  const double L = cumulative_.back();
  if (t <= t1_) return v_s_ * t + 0.5 * a1_ * t * t;
  const double d1 = v_s_ * t1_ + 0.5 * a1_ * t1_ * t1_;
  if (t <= t1_ + t2_) return d1 + v_p_ * (t - t1_);
  const double u = std::min(t - t1_ - t2_, t3_);
  return std::min(L, d1 + v_p_ * t2_ + v_p_ * u - 0.5 * a3_ * u * u);
}

Vec3 ReferenceTiming::at(double t) const {
  const double s = distance(std::clamp(t, 0.0, duration_) * stretch_);
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  if (it == cumulative_.end()) return path_.back();
  const std::size_t k = static_cast<std::size_t>(it - cumulative_.begin());
  const double seg = cumulative_[k] - cumulative_[k - 1];
  const double w = seg > 0.0 ? (s - cumulative_[k - 1]) / seg : 0.0;
  return path_[k - 1] + w * (path_[k] - path_[k - 1]);
}

}  // namespace omnitopo::planner
