#include "omnitopo/planner/local/local_planner.h"

#include <algorithm>
#include <cmath>

#include "omnitopo/planner/local/reference_timing.h"

namespace omnitopo::planner {

namespace {
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool fraction(double v) { return std::isfinite(v) && v > 0.0 && v <= 1.0; }
}  // namespace

Status LocalPlannerConfig::validate(const VehicleLimits& limits) const {
  if (Status s = limits.validate(); !s) return s;
  if (Status s = grid.validate(limits.radius); !s) return s;
  if (Status s = front_end.validate(); !s) return s;
  if (Status s = optimiser.validate(); !s) return s;
  const auto weight = [](double w) { return std::isfinite(w) && w >= 0.0; };
  if (!weight(weights.smoothness)) return Error{"must be finite and ≥ 0", "local_planner.weights.smoothness"};
  if (!weight(weights.guide)) return Error{"must be finite and ≥ 0", "local_planner.weights.guide"};
  if (!weight(weights.clearance)) return Error{"must be finite and ≥ 0", "local_planner.weights.clearance"};
  if (!weight(weights.feasibility)) return Error{"must be finite and ≥ 0", "local_planner.weights.feasibility"};
  if (!fraction(limit_fraction)) return Error{"must be in (0, 1]", "local_planner.limit_fraction"};
  if (!fraction(cruise_fraction)) return Error{"must be in (0, 1]", "local_planner.cruise_fraction"};
  if (!positive(knot_interval_s)) return Error{"must be finite and positive", "local_planner.knot_interval_s"};
  if (!positive(clearance_hard_m) || clearance_hard_m < limits.radius)
    return Error{"must be finite and ≥ the vehicle's radius", "local_planner.clearance_hard_m"};
  if (!(std::isfinite(clearance_safe_m) && clearance_safe_m >= clearance_hard_m))
    return Error{"must be finite and ≥ clearance_hard_m", "local_planner.clearance_safe_m"};
  if (attempts < 1) return Error{"must be at least 1", "local_planner.attempts"};
  // A free end velocity is followed by braking, which must fit between the clipped end and the window's faces.
  const double v_lim = limit_fraction * limits.v_max;
  if (front_end.window_edge_m < v_lim * v_lim / (2.0 * limits.a_max))
    return Error{"must leave room to brake from limit_fraction * v_max at a_max",
                 "local_planner.front_end.window_edge_m"};
  if (!(std::isfinite(field_margin_m) && field_margin_m >= clearance_safe_m))
    return Error{"must be finite and ≥ clearance_safe_m", "local_planner.field_margin_m"};
  if (!fraction(follower_speed_fraction)) return Error{"must be in (0, 1]", "local_planner.follower_speed_fraction"};
  if (!(positive(sample_dt) && sample_dt <= 0.01)) return Error{"must be in (0, 0.01] s", "local_planner.sample_dt"};
  if (!(std::isfinite(keep_min_remaining_s) && keep_min_remaining_s >= 0.0))
    return Error{"must be finite and ≥ 0", "local_planner.keep_min_remaining_s"};
  return Ok{};
}

LocalPlanner::LocalPlanner(const LocalPlannerConfig& cfg, const VehicleLimits& limits, LocalGrid grid,
                           std::function<double()> clock)
    : cfg_(cfg),
      limits_(limits),
      grid_(std::move(grid)),
      clock_(std::move(clock)),
      optimiser_(trajopt::makeOptimiser(cfg.backend, cfg.optimiser)) {}

Result<LocalPlanner> LocalPlanner::create(const LocalPlannerConfig& cfg, const VehicleLimits& limits,
                                          std::function<double()> clock) {
  if (Status s = cfg.validate(limits); !s) return s.error();
  if (!clock) return Error{"a clock is needed to time the stages", "local_planner.clock"};
  auto grid = LocalGrid::create(cfg.grid, limits.radius);
  if (!grid.ok()) return grid.error();
  return LocalPlanner(cfg, limits, std::move(grid).value(), std::move(clock));
}

std::size_t LocalPlanner::bytes() const { return grid_.bytes() + (kept_ ? kept_->bytes() : 0); }

std::optional<Trajectory> LocalPlanner::optimise(const VehicleState& s, const std::vector<Vec3>& path, bool end_at_rest,
                                                 double time_scale, LocalPlanStats& stats) {
  const double a_ref = 0.5 * cfg_.limit_fraction * limits_.a_max;
  const Vec3 dir = (path.back() - path.front()).norm() > 0.0 ? Vec3((path[1] - path[0]).normalized()) : Vec3::Zero();
  const double stop_time = s.v.norm() / a_ref;
  const ReferenceTiming timing(path, std::max(0.0, s.v.dot(dir)), cfg_.cruise_fraction * limits_.v_max, a_ref,
                               end_at_rest, std::max(4.0 * 0.5 * cfg_.knot_interval_s, stop_time), time_scale);
  const int spans = std::max(4, static_cast<int>(std::ceil(timing.duration() / cfg_.knot_interval_s)));
  trajopt::SplineProblem prob;
  prob.p0 = s.p;
  prob.v0 = s.v;
  prob.a0 = s.a;
  prob.p_end = path.back();
  prob.end_at_rest = end_at_rest;
  prob.dt = timing.duration() / spans;
  for (int k = 0; k < spans + 3; ++k) prob.reference.push_back(timing.at((k - 1) * prob.dt));
  prob.v_max = cfg_.limit_fraction * limits_.v_max;
  prob.a_max = cfg_.limit_fraction * limits_.a_max;
  prob.clearance_safe = cfg_.clearance_safe_m;
  prob.clearance_hard = cfg_.clearance_hard_m;
  prob.weights = cfg_.weights;
  prob.field = &grid_;
  auto r = optimiser_->optimise(prob);
  ++stats.attempts;
  if (!r.ok()) return std::nullopt;
  stats.optimiser_iterations += r.value().iterations;
  stats.cost = r.value().cost;
  const trajopt::UniformBSpline spline{s.t, prob.dt, r.value().control};
  std::vector<PolyPiece> pieces;
  for (std::size_t i = 0; i < spline.spans(); ++i)
    pieces.push_back(PolyPiece{s.t + static_cast<double>(i) * prob.dt, prob.dt, spline.span(i)});
  auto traj = Trajectory::fromPieces(pieces);
  if (!traj.ok()) return std::nullopt;
  OMNITOPO_ENSURES(
      "LOCAL-5", (traj.value().position(s.t) - s.p).norm() < 1e-6 && (traj.value().velocity(s.t) - s.v).norm() < 1e-6);
  // A free end velocity is followed by braking, so that the trajectory as flown ends at rest.
  return end_at_rest ? traj.value() : traj.value().brakeAt(traj.value().endTime(), limits_.a_max);
}

CertificateConfig LocalPlanner::certificateConfig() const { return {limits_.v_max, limits_.a_max, cfg_.sample_dt}; }

void LocalPlanner::fallBack(const VehicleState& s, const std::vector<Vec3>& path, LocalPlan& out) const {
  const CertificateConfig cc = certificateConfig();
  const Trajectory stop = Trajectory::stop(s.p, s.v, s.t, limits_.a_max);
  out.stats.failed = true;
  if (path.size() >= 2) {
    std::vector<Vec3> points{stop.endPosition()};
    points.insert(points.end(), path.begin() + 1, path.end());
    auto follow =
        Trajectory::restToRest(points, stop.endTime(), cfg_.follower_speed_fraction * limits_.v_max, limits_.a_max);
    if (follow.ok()) {
      const Trajectory t = stop.then(follow.value());
      const Certificate c = certify(t, grid_, cc, s.t);
      if (c.ok) {
        out.trajectory = t;
        out.certificate = c;
        out.stats.fallback = Fallback::Follower;
        return;
      }
    }
  }
  out.trajectory = stop;
  out.certificate = certify(stop, grid_, cc, s.t);
  out.stats.fallback = Fallback::Stop;
}

bool LocalPlanner::escape(const VehicleState& s, const std::vector<Vec3>& guide, LocalPlan& out) const {
  CertificateConfig cc = certificateConfig();
  const Trajectory stop = Trajectory::stop(s.p, s.v, s.t, limits_.a_max);
  const Vec3 from = stop.endPosition();
  const std::optional<Vec3> to = escapePoint(grid_, from, joinGuide(from, guide)[1], cfg_.front_end);
  if (!to) return false;
  auto out_of =
      Trajectory::restToRest({from, *to}, stop.endTime(), cfg_.follower_speed_fraction * limits_.v_max, limits_.a_max);
  if (!out_of.ok()) return false;
  const Trajectory t = stop.then(out_of.value());
  // Everything but the clearance, which may not fall below the start's (the certificate's own minimum); its
  // minimum is read exactly up to the start's.
  const double at_start = grid_.clearanceBound(s.p), at_from = grid_.clearanceBound(from);
  cc.exact_clearance_m = std::max({cc.exact_clearance_m, at_start, at_from});
  const Certificate c = certify(t, grid_, cc, s.t);
  if (!(c.inside_window && c.max_speed <= cc.v_max * (1.0 + 1e-9) && c.max_acc <= cc.a_max * (1.0 + 1e-9) &&
        c.min_clearance_m >= std::min(at_start, at_from) - 1e-12))
    return false;
  out.trajectory = t;
  out.certificate = c;
  out.stats.failed = true;
  out.stats.fallback = Fallback::Escape;
  return true;
}

Result<LocalPlan> LocalPlanner::plan(const Frame& frame, const VehicleState& state, const std::vector<Vec3>& guide_W,
                                     bool is_final_target, const std::optional<Eigen::AlignedBox3d>& bounds_W) {
  if (!(std::isfinite(state.t) && state.p.allFinite() && state.v.allFinite() && state.a.allFinite()))
    return Error{"must be finite", "local_planner.state"};
  if (guide_W.empty()) return Error{"needs at least one point", "local_planner.guide"};
  for (std::size_t k = 0; k < guide_W.size(); ++k)
    if (!guide_W[k].allFinite()) return Error{"is not finite", "local_planner.guide[" + std::to_string(k) + "]"};
  OMNITOPO_EXPECTS("LOCAL-7", !guide_W.empty() && state.p.allFinite() && state.v.allFinite());
  const double t_begin = clock_();
  LocalPlan out;
  if (Status s = grid_.build(frame, bounds_W); !s) return s.error();
  const double t_grid = clock_();
  out.stats.grid_ms = (t_grid - t_begin) * 1e3;
  const CertificateConfig cc = certificateConfig();
  auto finish = [&](LocalPlan& plan) {
    const Certificate& c = plan.certificate;
    OMNITOPO_ENSURES("LOCAL-6",
                     (plan.trajectory.position(state.t) - state.p).norm() < 1e-6 &&
                         (!c.ok || (c.inside_window && c.max_speed <= limits_.v_max * (1.0 + 1e-9) &&
                                    c.max_acc <= limits_.a_max * (1.0 + 1e-9) && c.min_clearance_m >= limits_.radius)));
    plan.stats.total_ms = (clock_() - t_begin) * 1e3;
    return std::move(plan);
  };

  // Fast path: the last certified plan is for the same goal, is being flown, still has enough left (or ends at
  // rest where the front end ended and has not ended yet), and still passes the certificate on this frame's grid.
  if (kept_ && (kept_goal_ - guide_W.back()).norm() < 1e-6 && state.t >= kept_->startTime() &&
      (kept_->position(state.t) - state.p).norm() < 0.02 && (kept_->velocity(state.t) - state.v).norm() < 0.05 &&
      (kept_rest_ ? state.t < kept_->endTime() : kept_until_ - state.t >= cfg_.keep_min_remaining_s)) {
    const Certificate c = certify(*kept_, grid_, cc, state.t);
    out.stats.certify_ms = (clock_() - t_grid) * 1e3;
    if (c.ok) {
      out.trajectory = *kept_;
      out.certificate = c;
      out.stats.fast_path = true;
      return finish(out);
    }
  }
  kept_.reset();

  const double t_front = clock_();
  auto front = frontEndPath(grid_, state.p, guide_W, cfg_.front_end);
  out.stats.front_end_ms = (clock_() - t_front) * 1e3;
  if (!front.ok()) {
    if (front.error().where != "front_end.start" || !escape(state, guide_W, out)) fallBack(state, {}, out);
    return finish(out);
  }
  out.front_path = front.value().points;
  out.stats.used_rrt = front.value().used_rrt;
  // Not cut: the path ends at the target (or a point beside it with room), or where the window or an obstacle
  // ends the guide; nothing is flown beyond it.
  const bool rest = is_final_target && !front.value().cut;
  const double t_field = clock_();
  // The field where the optimiser can go: around the front-end path, with room for the soft clearance (beyond
  // it the field may miss obstacles; the certificate reads the occupancy itself, not this field).
  Eigen::AlignedBox3d region(state.p);
  for (const Vec3& q : out.front_path) region.extend(q);
  grid_.computeDistanceField(Eigen::AlignedBox3d(region.min() - Vec3::Constant(cfg_.field_margin_m),
                                                 region.max() + Vec3::Constant(cfg_.field_margin_m)));
  out.stats.field_ms = (clock_() - t_field) * 1e3;
  for (int attempt = 0; attempt < cfg_.attempts; ++attempt) {
    const double t_opt = clock_();
    const bool end_at_rest = rest || attempt > 0;  // a braking tail that fails is retried ending at rest
    auto traj = optimise(state, out.front_path, end_at_rest, std::pow(1.5, attempt), out.stats);
    const double t_cert = clock_();
    out.stats.optimise_ms += (t_cert - t_opt) * 1e3;
    if (!traj) continue;
    const Certificate c = certify(*traj, grid_, cc, state.t);
    out.stats.certify_ms += (clock_() - t_cert) * 1e3;
    if (!c.ok) continue;
    out.trajectory = *traj;
    out.certificate = c;
    kept_ = *traj;
    kept_goal_ = guide_W.back();
    kept_rest_ = end_at_rest && rest;
    kept_until_ =
        traj->pieces().empty() ? traj->endTime() : traj->pieces().back().t_start + traj->pieces().back().duration;
    return finish(out);
  }
  fallBack(state, out.front_path, out);
  return finish(out);
}

}  // namespace omnitopo::planner
