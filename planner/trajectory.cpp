#include "planner/trajectory.h"

#include <algorithm>
#include <cmath>

namespace omnitopo::planner {

Trajectory Trajectory::hold(const Vec3& p, double t0) {
  Trajectory t;
  t.t0_ = t0;
  t.start_ = p;
  return t;
}

Result<Trajectory> Trajectory::restToRest(const std::vector<Vec3>& points, double t0, double v_max, double a_max) {
  if (points.empty()) return Error{"needs at least one point", "trajectory"};
  if (!(std::isfinite(v_max) && v_max > 0.0)) return Error{"must be finite and positive", "trajectory.v_max"};
  if (!(std::isfinite(a_max) && a_max > 0.0)) return Error{"must be finite and positive", "trajectory.a_max"};
  if (!std::isfinite(t0)) return Error{"start time must be finite", "trajectory.t0"};
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!points[k].allFinite()) return Error{"point is not finite", "trajectory.points[" + std::to_string(k) + "]"};
  Trajectory t = hold(points.front(), t0);
  double time = t0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Vec3 d = points[k] - points[k - 1];
    const double L = d.norm();
    if (L == 0.0) continue;
    const Vec3 u = d / L;
    // Time-optimal from rest to rest: full acceleration, cruise at v_max if it is reached, full braking.
    const double v_peak = std::min(v_max, std::sqrt(L * a_max));
    const double t_acc = v_peak / a_max;
    const double t_cruise = (L - v_peak * v_peak / a_max) / v_peak;
    Arc acc{points[k - 1], u, time, t_acc, 0.0, a_max};
    t.arcs_.push_back(acc);
    time += t_acc;
    if (t_cruise > 0.0) {
      t.arcs_.push_back(Arc{acc.end(), u, time, t_cruise, v_peak, 0.0});
      time += t_cruise;
    }
    t.arcs_.push_back(Arc{t.arcs_.back().end(), u, time, t_acc, v_peak, -a_max});
    time += t_acc;
    // The braking arc ends within rounding of points[k]; the next piece starts exactly there.
  }
  OMNITOPO_ENSURES("PLAN-3", std::all_of(t.arcs_.begin(), t.arcs_.end(), [&](const Arc& a) {
                     return a.v0 <= v_max * (1 + 1e-12) && std::abs(a.a) <= a_max && a.speed(a.duration) >= -1e-9;
                   }));
  return t;
}

Trajectory Trajectory::brakeAt(double t, double a_max) const {
  OMNITOPO_EXPECTS("PLAN-3", std::isfinite(t) && a_max > 0.0);
  Trajectory out = hold(start_, t0_);
  for (const Arc& a : arcs_) {
    if (a.t_start + a.duration <= t) {
      out.arcs_.push_back(a);
      continue;
    }
    if (a.t_start < t) {
      Arc cut = a;
      cut.duration = t - a.t_start;
      out.arcs_.push_back(cut);
    }
    break;
  }
  const Vec3 v = velocity(t);
  const double speed = v.norm();
  if (speed > 0.0) {
    const double start = std::max(t, t0_);
    out.arcs_.push_back(Arc{position(t), v / speed, start, speed / a_max, speed, -a_max});
  }
  return out;
}

Trajectory Trajectory::then(const Trajectory& next) const {
  OMNITOPO_EXPECTS("EXPL-4", std::abs(next.t0_ - endTime()) < 1e-9 && (next.start_ - endPosition()).norm() < 1e-6);
  Trajectory out = *this;
  out.arcs_.insert(out.arcs_.end(), next.arcs_.begin(), next.arcs_.end());
  return out;
}

const Arc* Trajectory::arcAt(double t) const {
  if (arcs_.empty() || t < t0_) return nullptr;
  auto it = std::upper_bound(arcs_.begin(), arcs_.end(), t, [](double x, const Arc& a) { return x < a.t_start; });
  if (it == arcs_.begin()) return nullptr;
  const Arc* a = &*std::prev(it);
  return t <= a->t_start + a->duration ? a : nullptr;
}

Vec3 Trajectory::position(double t) const {
  if (t <= t0_ || arcs_.empty()) return start_;
  if (t >= endTime()) return endPosition();
  const Arc* a = arcAt(t);
  return a ? a->origin + a->distance(t - a->t_start) * a->direction : endPosition();
}

Vec3 Trajectory::velocity(double t) const {
  const Arc* a = arcAt(t);
  return a ? Vec3(std::max(0.0, a->speed(t - a->t_start)) * a->direction) : Vec3::Zero();
}

Vec3 Trajectory::acceleration(double t) const {
  const Arc* a = arcAt(t);
  return a ? Vec3(a->a * a->direction) : Vec3::Zero();
}

double Trajectory::length() const {
  double L = 0.0;
  for (const Arc& a : arcs_) L += std::abs(a.distance(a.duration));
  return L;
}

}  // namespace omnitopo::planner
