#include "omnitopo/planner/trajectory.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace omnitopo::planner {

namespace {
// Appends the parts (Arc or PolyPiece: t_start, duration) of `parts` before time t to `out`, the one running at
// t cut there.
template <typename Part>
void keepUntil(const std::vector<Part>& parts, double t, std::vector<Part>& out) {
  for (const Part& p : parts) {
    if (p.t_start + p.duration <= t) {
      out.push_back(p);
      continue;
    }
    if (p.t_start < t) {
      Part cut = p;
      cut.duration = t - p.t_start;
      out.push_back(cut);
    }
    break;
  }
}
}  // namespace

Trajectory Trajectory::hold(const Vec3& p, double t0) {
  Trajectory t;
  t.t0_ = t0;
  t.start_ = p;
  return t;
}

Trajectory Trajectory::stop(const Vec3& p, const Vec3& v, double t, double a_max) {
  OMNITOPO_EXPECTS("PLAN-3", p.allFinite() && v.allFinite() && std::isfinite(t) && a_max > 0.0);
  Trajectory out = hold(p, t);
  const double speed = v.norm();
  if (speed > 0.0) out.arcs_.push_back(Arc{p, v / speed, t, speed / a_max, speed, -a_max});
  return out;
}

Result<Trajectory> Trajectory::fromPieces(const std::vector<PolyPiece>& pieces) {
  if (pieces.empty()) return Error{"needs at least one piece", "trajectory.pieces"};
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const PolyPiece& p = pieces[k];
    const std::string where = "trajectory.pieces[" + std::to_string(k) + "]";
    if (!(std::isfinite(p.t_start) && std::isfinite(p.duration) && p.duration > 0.0 && p.coeffs.allFinite()))
      return Error{"start, duration and coefficients must be finite, duration positive", where};
    if (k > 0) {
      const PolyPiece& q = pieces[k - 1];
      if (std::abs(q.t_start + q.duration - p.t_start) > 1e-9 || (q.end() - p.position(0.0)).norm() > 1e-6)
        return Error{"does not start when and where the previous piece ends", where};
    }
  }
  Trajectory t = hold(pieces.front().position(0.0), pieces.front().t_start);
  t.pieces_ = pieces;
  OMNITOPO_ENSURES("LOCAL-8", t.endTime() == pieces.back().t_start + pieces.back().duration &&
                                  t.endPosition() == pieces.back().end());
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
  keepUntil(arcs_, t, out.arcs_);
  keepUntil(pieces_, t, out.pieces_);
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
  out.pieces_.insert(out.pieces_.end(), next.pieces_.begin(), next.pieces_.end());
  return out;
}

double Trajectory::endTime() const {
  const double arcs_end = arcs_.empty() ? t0_ : arcs_.back().t_start + arcs_.back().duration;
  const double pieces_end = pieces_.empty() ? t0_ : pieces_.back().t_start + pieces_.back().duration;
  return std::max(arcs_end, pieces_end);
}

Vec3 Trajectory::endPosition() const {
  if (pieces_.empty()) return arcs_.empty() ? start_ : arcs_.back().end();
  if (arcs_.empty()) return pieces_.back().end();
  const PolyPiece& p = pieces_.back();
  return p.t_start + p.duration > arcs_.back().t_start + arcs_.back().duration ? p.end() : arcs_.back().end();
}

const PolyPiece* Trajectory::pieceAt(double t) const {
  if (pieces_.empty() || t < t0_) return nullptr;
  auto it =
      std::upper_bound(pieces_.begin(), pieces_.end(), t, [](double x, const PolyPiece& p) { return x < p.t_start; });
  if (it == pieces_.begin()) return nullptr;
  const PolyPiece* p = &*std::prev(it);
  return t <= p->t_start + p->duration ? p : nullptr;
}

const Arc* Trajectory::arcAt(double t) const {
  if (arcs_.empty() || t < t0_) return nullptr;
  auto it = std::upper_bound(arcs_.begin(), arcs_.end(), t, [](double x, const Arc& a) { return x < a.t_start; });
  if (it == arcs_.begin()) return nullptr;
  const Arc* a = &*std::prev(it);
  return t <= a->t_start + a->duration ? a : nullptr;
}

Vec3 Trajectory::position(double t) const {
  if (t <= t0_) return start_;
  if (t >= endTime()) return endPosition();
  if (const Arc* a = arcAt(t)) return a->origin + a->distance(t - a->t_start) * a->direction;
  if (const PolyPiece* p = pieceAt(t)) return p->position(t - p->t_start);
  return endPosition();
}

Vec3 Trajectory::velocity(double t) const {
  if (const Arc* a = arcAt(t)) return std::max(0.0, a->speed(t - a->t_start)) * a->direction;
  if (const PolyPiece* p = pieceAt(t)) return p->velocity(t - p->t_start);
  return Vec3::Zero();
}

Vec3 Trajectory::acceleration(double t) const {
  if (const Arc* a = arcAt(t)) return a->a * a->direction;
  if (const PolyPiece* p = pieceAt(t)) return p->acceleration(t - p->t_start);
  return Vec3::Zero();
}

double Trajectory::length() const {
  double L = 0.0;
  for (const Arc& a : arcs_) L += std::abs(a.distance(a.duration));
  // Composite Simpson on the speed of each piece (a smooth function: the error falls as h⁴).
  constexpr int kIntervals = 32;
  for (const PolyPiece& p : pieces_) {
    const double h = p.duration / kIntervals;
    double sum = p.velocity(0.0).norm() + p.velocity(p.duration).norm();
    for (int i = 1; i < kIntervals; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * p.velocity(i * h).norm();
    L += sum * h / 3.0;
  }
  return L;
}

}  // namespace omnitopo::planner
