// A trajectory's checkpoint state (spec/checkpoint.md CKPT-3): every double as its bits, so a resumed run flies the
// same positions at the same times.
#include "omnitopo/planner/trajectory.h"

namespace omnitopo::planner {

namespace {
// No arc or piece the planner makes lasts this long; a longer one is damage, and would take a reader that samples
// it (the certificate, the simulator) without bound.
constexpr double kMaxPieceS = 600.0;
}  // namespace

void Trajectory::saveState(StateWriter& out) const {
  out.f64(t0_);
  out.vec3(start_);
  out.vector(arcs_, [](StateWriter& w, const Arc& a) {
    w.vec3(a.origin);
    w.vec3(a.direction);
    w.f64(a.t_start);
    w.f64(a.duration);
    w.f64(a.v0);
    w.f64(a.a);
  });
  out.vector(pieces_, [](StateWriter& w, const PolyPiece& p) {
    w.f64(p.t_start);
    w.f64(p.duration);
    for (int k = 0; k < 4; ++k) w.vec3(p.coeffs.col(k));
  });
}

void Trajectory::loadState(StateReader& in) {
  t0_ = in.finite("trajectory.start_time");
  start_ = in.finiteVec3("trajectory.start");
  in.vector(arcs_, "trajectory.arcs", 80, [](StateReader& r, Arc& a) {
    a.origin = r.finiteVec3("trajectory.arc.origin");
    a.direction = r.finiteVec3("trajectory.arc.direction");
    a.t_start = r.finite("trajectory.arc.t_start");
    a.duration = r.finite("trajectory.arc.duration");
    a.v0 = r.finite("trajectory.arc.v0");
    a.a = r.finite("trajectory.arc.a");
    if (r.ok() && (a.duration < 0.0 || a.duration > kMaxPieceS || a.v0 < 0.0))
      r.failAt("duration must be in [0, 600] s and speed not negative", "trajectory.arc");
  });
  in.vector(pieces_, "trajectory.pieces", 112, [](StateReader& r, PolyPiece& p) {
    p.t_start = r.finite("trajectory.piece.t_start");
    p.duration = r.finite("trajectory.piece.duration");
    for (int k = 0; k < 4; ++k) p.coeffs.col(k) = r.finiteVec3("trajectory.piece.coeffs");
    if (r.ok() && !(p.duration > 0.0 && p.duration <= kMaxPieceS))
      r.failAt("duration must be positive and at most 600 s", "trajectory.piece");
  });
}

}  // namespace omnitopo::planner
