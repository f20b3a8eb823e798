#include "planner/explorer.h"

#include <algorithm>
#include <cmath>

#include "core/segment.h"
#include "planner/guide_progress.h"
#include "planner/path_shortcut.h"

namespace omnitopo::planner {

ExplorerConfig ExplorerConfig::paperLiteral() {
  ExplorerConfig c;
  c.graph = GraphConfig::paperLiteral();
  c.correction_confirmations = 1;
  c.correction_visits = false;
  c.blocked_confirmations = 0;
  c.visit_clearance = 0.0;
  c.fly_through_nodes = false;
  return c;
}

Status ExplorerConfig::validate() const {
  if (Status s = graph.validate(); !s) return s;
  if (Status s = global.validate(); !s) return s;
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(v_max)) return Error{"must be finite and positive", "explorer.v_max"};
  if (!positive(a_max)) return Error{"must be finite and positive", "explorer.a_max"};
  if (!positive(reach_radius)) return Error{"must be finite and positive", "explorer.reach_radius"};
  if (!(std::isfinite(correction_range) && correction_range >= 0.0))
    return Error{"must be finite and ≥ 0", "explorer.correction_range"};
  if (correction_confirmations < 1) return Error{"must be at least 1", "explorer.correction_confirmations"};
  if (blocked_confirmations < 0) return Error{"must be ≥ 0 (0: no check)", "explorer.blocked_confirmations"};
  if (!(std::isfinite(blocked_lookahead) && blocked_lookahead >= 0.0))
    return Error{"must be finite and ≥ 0", "explorer.blocked_lookahead"};
  if (!(std::isfinite(blocked_half_width) && blocked_half_width >= 0.0))
    return Error{"must be finite and ≥ 0", "explorer.blocked_half_width"};
  if (!(std::isfinite(blocked_visit_margin) && blocked_visit_margin >= 0.0))
    return Error{"must be finite and ≥ 0", "explorer.blocked_visit_margin"};
  if (!positive(blocked_height)) return Error{"must be finite and positive", "explorer.blocked_height"};
  if (max_attempts < 1) return Error{"must be at least 1", "explorer.max_attempts"};
  if (!(std::isfinite(attempt_grace_s) && attempt_grace_s >= 0.0))
    return Error{"must be finite and ≥ 0", "explorer.attempt_grace_s"};
  if (!positive(progress_timeout_s)) return Error{"must be finite and positive", "explorer.progress_timeout_s"};
  if (visit_wait_frames < 0) return Error{"must be ≥ 0", "explorer.visit_wait_frames"};
  if (!(std::isfinite(visit_clearance) && visit_clearance >= 0.0 && visit_clearance < graph.descriptor.d_max))
    return Error{"must be finite, ≥ 0 and below d_max", "explorer.visit_clearance"};
  if (fly_through_nodes &&
      !(graph.visibility.rule == SightRule::Corridor && graph.visibility.corridor_half_width > blocked_half_width))
    return Error{"needs the Corridor sight rule with graph.visibility.corridor_half_width above blocked_half_width",
                 "explorer.fly_through_nodes"};
  if (local_motion == LocalMotion::Optimised) return local.validate();
  return Ok{};
}

namespace {

// The rest of a polyline from its point nearest p: that distance plus the length after it, and the index of the
// nearest segment (0 for a single point).
std::pair<double, std::size_t> remainingAlong(const std::vector<Vec3>& line, const Vec3& p) {
  if (line.size() < 2) return {line.empty() ? 0.0 : (line.front() - p).norm(), 0};
  double best = std::numeric_limits<double>::infinity(), rest = 0.0;
  std::size_t seg = 0;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec3 q = closestPointOnSegment(p, line[k], line[k + 1]);
    if (const double dist = (q - p).norm(); dist < best) {
      best = dist;
      seg = k;
      rest = (line[k + 1] - q).norm();
    }
  }
  for (std::size_t k = seg + 1; k + 1 < line.size(); ++k) rest += (line[k + 1] - line[k]).norm();
  return {best + rest, seg};
}

}  // namespace

Explorer::Explorer(const ExplorerConfig& cfg, TopoGraph graph, std::optional<LocalPlanner> local,
                   std::function<double()> clock)
    : cfg_(cfg), graph_(std::move(graph)), clock_(std::move(clock)), local_(std::move(local)) {}

Result<Explorer> Explorer::create(const ExplorerConfig& config, std::function<double()> clock) {
  ExplorerConfig cfg = config;
  cfg.local.v_max = cfg.v_max;
  cfg.local.a_max = cfg.a_max;
  if (Status s = cfg.validate(); !s) return s.error();
  if (!clock) return Error{"a clock is needed to time the modules", "explorer.clock"};
  auto g = TopoGraph::create(cfg.graph);
  if (!g.ok()) return g.error();
  std::optional<LocalPlanner> local;
  if (cfg.local_motion == LocalMotion::Optimised) {
    auto lp = LocalPlanner::create(cfg.local, clock);
    if (!lp.ok()) return lp.error();
    local.emplace(std::move(lp).value());
  }
  return Explorer(cfg, std::move(g).value(), std::move(local), std::move(clock));
}

bool Explorer::onFinalLeg(double t) const {
  if (local_) return guide_next_ + 1 >= guide_.size();
  return !arrivals_.empty() && arrivals_.back().second == target_ &&
         (arrivals_.size() == 1 || arrivals_[arrivals_.size() - 2].first <= t);
}

Vec3 Explorer::reachableByLocal(const Vec3& p_W) const {
  if (!cfg_.graph.bounds) return p_W;
  // The local grid's usable window keeps boundsMargin() inside the flight bounds, and the front end lets a
  // trajectory come to rest half a cell further in: a node nearer a face than that is flown to the nearest point
  // there (within reach_radius of it while the margin is less, so that it is still visited).
  const double margin = cfg_.local.grid.boundsMargin() + 0.5 * cfg_.local.grid.resolution;
  const Vec3 lo = cfg_.graph.bounds->min + Vec3::Constant(margin);
  const Vec3 hi = cfg_.graph.bounds->max - Vec3::Constant(margin);
  Vec3 q = p_W;
  for (int d = 0; d < 3; ++d)
    if (lo[d] <= hi[d]) q[d] = std::clamp(q[d], lo[d], hi[d]);
  return q;
}

void Explorer::planLocal(const Frame& frame, double t, Step& out) {
  const double t0 = clock_();
  ++stats_.local_plans;
  // From the commanded state (no jump, EXPL-4); a vehicle at rest starts where the frame says it is.
  const bool moving = trajectory_.velocity(t).norm() > 0.0;
  const VehicleState state{t, moving ? trajectory_.position(t) : Vec3(frame.T_W_B.translation()),
                           moving ? trajectory_.velocity(t) : Vec3::Zero(),
                           moving ? trajectory_.acceleration(t) : Vec3::Zero()};
  std::optional<Eigen::AlignedBox3d> bounds;
  if (cfg_.graph.bounds) bounds = Eigen::AlignedBox3d(cfg_.graph.bounds->min, cfg_.graph.bounds->max);
  // The rest of the node path from where the vehicle starts: the local planner joins it at its first leg.
  local_guide_.assign(1, state.p);
  local_guide_.insert(local_guide_.end(), guide_.begin() + static_cast<std::ptrdiff_t>(guide_next_), guide_.end());
  auto r = local_->plan(frame, state, local_guide_, true, bounds);
  // The frame and the guide were checked already: an Error here is a bug, not bad data.
  OMNITOPO_ENSURES("EXPL-6", r.ok());
  const LocalPlan& lp = r.value();
  const LocalPlanStats& st = lp.stats;
  OMNITOPO_ENSURES("EXPL-6", lp.certificate.ok || st.fallback != Fallback::None);
  if (!st.fast_path) ++stats_.local_replans;
  if (st.used_rrt) ++stats_.rrt_uses;
  if (st.failed) ++stats_.optimiser_failures;
  if (st.fallback == Fallback::Follower) ++stats_.fallback_follower;
  if (st.fallback == Fallback::Stop) ++stats_.fallback_stop;
  if (st.fallback == Fallback::Escape) ++stats_.fallback_escape;
  if (lp.certificate.ok) {
    stats_.certified_max_speed = std::max(stats_.certified_max_speed, lp.certificate.max_speed);
    stats_.certified_max_acc = std::max(stats_.certified_max_acc, lp.certificate.max_acc);
    stats_.certified_min_clearance_m = std::min(stats_.certified_min_clearance_m, lp.certificate.min_clearance_m);
  }
  trajectory_ = lp.trajectory;
  out.command.replanned = out.command.replanned || !st.fast_path;
  out.timing.local_traj_ms += (clock_() - t0) * 1e3;
}

NodeId Explorer::lastPassedWaypoint(double t) const {
  NodeId passed;
  for (const auto& [time, id] : arrivals_) {
    if (time > t) break;
    const Node* n = graph_.find(id);
    if (n && n->type == NodeType::Waypoint) passed = id;
  }
  return passed;
}

Descriptor Explorer::bandDescriptor(const Frame& frame) const {
  // The vehicle's own height band, not the graph's: what passes over or under the body is no block.
  DescriptorConfig band = cfg_.graph.descriptor;
  band.height = cfg_.blocked_height;
  auto described = makeDescriptor(frame.points_B, frame.T_W_B.linear(), band);
  OMNITOPO_ENSURES("EXPL-3", described.ok());
  return std::move(described).value().descriptor;
}

std::optional<double> Explorer::blockedAhead(const Frame& frame, std::optional<Descriptor>& band, const Vec3& position,
                                             double t) const {
  const Vec3 v = trajectory_.velocity(t);
  // While braking from the previous plan the vehicle is stopping anyway: only the new plan's pieces count.
  if (cfg_.blocked_confirmations == 0 || v.norm() < 1e-6 || t < plan_start_) return std::nullopt;
  // The rest of the straight piece being flown, up to the look-ahead.
  const Arc* arc = nullptr;
  for (const Arc& a : trajectory_.arcs())
    if (a.t_start <= t && t <= a.t_start + a.duration) arc = &a;
  if (!arc) return std::nullopt;
  Vec3 piece_end = arc->end();
  for (const Arc& a : trajectory_.arcs())
    if (a.t_start >= arc->t_start && a.direction == arc->direction)
      piece_end = a.end();
    else if (a.t_start > arc->t_start)
      break;
  const double ahead = std::min(cfg_.blocked_lookahead, (piece_end - position).norm());
  if (ahead <= 1e-6) return std::nullopt;
  if (!band) band = bandDescriptor(frame);  // only now: most frames are at rest or braking
  VisibilityConfig corridor = cfg_.graph.visibility;
  corridor.rule = SightRule::Corridor;
  corridor.corridor_half_width = cfg_.blocked_half_width;
  const Vec3 dir = v.normalized();
  const auto blockedTo = [&](double range) {
    return sightLine(*band, graph_.geometry(), position, position + range * dir, cfg_.graph.descriptor.height,
                     corridor) == Sight::BlockedByObstacle;
  };
  if (!blockedTo(ahead)) return std::nullopt;
  // Blocked is monotone in range (a longer corridor contains the shorter one): bisect to 1 cm.
  double lo = 0.0, hi = ahead;
  while (hi - lo > 0.01) {
    const double m = 0.5 * (lo + hi);
    (blockedTo(m) ? hi : lo) = m;
  }
  return lo;
}

void Explorer::avoidLegAt(double t) {
  const auto end = std::find_if(arrivals_.begin(), arrivals_.end(), [&](const auto& a) { return a.first >= t; });
  if (end == arrivals_.end()) return;
  const NodeId from = end == arrivals_.begin() ? plan_origin_ : std::prev(end)->second;
  if (from.valid() && from != end->second) blocked_edges_.insert(from, end->second);
  stats_.blocked_edges = blocked_edges_.size();
}

NodeId Explorer::planningOrigin(const Descriptor& D, const Vec3& position) const {
  const Node* cur = graph_.find(current_);
  if (!cur || (cur->position_W - position).norm() <= cfg_.reach_radius) return current_;
  // Between nodes (after a stop on the way): the nearest waypoint this frame sees a clear corridor to, so the
  // first leg of the new plan is not the one that was just found blocked.
  NodeId best;
  double best_d = 0.0;
  for (NodeId id : graph_.nodesWithin(position, cfg_.graph.descriptor.d_max)) {
    const Node* n = graph_.find(id);
    if (n->type != NodeType::Waypoint) continue;
    const double d = (n->position_W - position).norm();
    if (best.valid() && d >= best_d) continue;
    if (sightLine(D, graph_.geometry(), position, n->position_W, cfg_.graph.descriptor.height, cfg_.graph.visibility) ==
        Sight::Clear) {
      best = id;
      best_d = d;
    }
  }
  return best.valid() ? best : current_;
}

void Explorer::dropTarget() {
  target_ = NodeId{};
  invalid_streak_ = 0;
  blocked_streak_ = 0;
  visit_waits_ = 0;
  visit_at_rest_ = false;
  visit_point_.reset();
}

std::optional<Vec3> Explorer::clearerVisitPoint(const Descriptor& D, const Vec3& position) const {
  const double c = cfg_.visit_clearance;
  Eigen::Vector2d push = Eigen::Vector2d::Zero();
  double nearest = c;
  for (int j = 0; j < D.size(); ++j) {
    if (D[j] >= c) continue;
    const double a = (j + 0.5) * D.sectorWidthRad();
    push -= (c - D[j]) * Eigen::Vector2d(std::cos(a), std::sin(a));
    nearest = std::min(nearest, static_cast<double>(D[j]));
  }
  // Returns on opposite sides (a narrow passage) cancel: no way to more clearance, visit where it stands.
  if (push.norm() < 1e-3) return std::nullopt;
  const Eigen::Vector2d step = (c - nearest) * push.normalized();
  Vec3 p(position.x() + step.x(), position.y() + step.y(), position.z());
  if (local_) p = reachableByLocal(p);
  if (cfg_.graph.bounds && !cfg_.graph.bounds->contains(p)) return std::nullopt;
  return p;
}

void Explorer::flyTo(const Frame& frame, const Vec3& p, double t, Step& out) {
  OMNITOPO_EXPECTS("EXPL-4", trajectory_.velocity(t).norm() < 1e-9);
  const Vec3 position = frame.T_W_B.translation();
  arrivals_.clear();
  out.command.replanned = true;
  if (local_) {
    guide_.assign(1, p);
    guide_next_ = 0;
    progress_best_ = remainingFrom(guide_, position, guide_next_);
    progress_time_ = t;
    planLocal(frame, t, out);
    return;
  }
  const double t0 = clock_();
  auto leg = Trajectory::restToRest({position, p}, t, cfg_.v_max, cfg_.a_max);
  OMNITOPO_ENSURES("EXPL-4", leg.ok());
  trajectory_ = std::move(leg).value();
  plan_start_ = t;
  plan_origin_ = NodeId{};
  arrivals_.push_back({trajectory_.endTime(), target_});
  guide_ = {position, p};
  progress_best_ = remainingAlong(guide_, position).first;
  progress_time_ = t;
  out.timing.local_traj_ms += (clock_() - t0) * 1e3;
}

void Explorer::stopToVisit(double t, Step& out) {
  visit_at_rest_ = true;
  blocked_streak_ = 0;
  invalid_streak_ = 0;
  const Vec3 p0 = trajectory_.position(t), v0 = trajectory_.velocity(t);
  trajectory_ = trajectory_.brakeAt(t, cfg_.a_max);
  out.command.replanned = true;
  OMNITOPO_ENSURES("EXPL-4",
                   (trajectory_.position(t) - p0).norm() < 1e-9 && (trajectory_.velocity(t) - v0).norm() < 1e-9);
}

void Explorer::failAttempt(NodeId target) {
  OMNITOPO_EXPECTS("EXPL-3", graph_.find(target) != nullptr);
  if (++attempts_[target] >= cfg_.max_attempts) {
    const Status s = graph_.removeFrontier(target);
    OMNITOPO_ENSURES("EXPL-3", s.ok());
    ++stats_.unreachable_removed;
    attempts_.erase(target);
  }
  dropTarget();
}

void Explorer::plan(const Frame& frame, const Descriptor& D, const Vec3& position, double t, Step& out) {
  const double t1 = clock_();
  current_ = planningOrigin(D, position);
  ++stats_.replans;
  // Continue from the current state: brake first if the vehicle is moving (EXPL-4: no velocity jump).
  const bool moving = trajectory_.velocity(t).norm() > 0.0;
  const Trajectory prefix = moving ? trajectory_.brakeAt(t, cfg_.a_max) : Trajectory::hold(position, t);
  const Vec3 expected_p = moving ? trajectory_.position(t) : position;
  const Vec3 expected_v = moving ? trajectory_.velocity(t) : Vec3::Zero();
  atsp::Options opt;
  opt.now_s = clock_;
  auto gp =
      graph_.frontierCount() == 0 ? std::nullopt : planGlobal(graph_, current_, {}, cfg_.global, opt, blocked_edges_);
  if (!gp && graph_.frontierCount() > 0) {
    // Every frontier left is cut off by blocked edges (EXPL-3): unreachable, removed and counted.
    for (NodeId f : graph_.frontierIds()) {
      const Status s = graph_.removeFrontier(f);
      OMNITOPO_ENSURES("EXPL-3", s.ok());
      ++stats_.unreachable_removed;
      attempts_.erase(f);
    }
  }
  const double t2 = clock_();
  out.timing.global_path_ms = (t2 - t1) * 1e3;
  if (gp && gp->used_atsp) ++stats_.atsp_calls;
  arrivals_.clear();
  if (!gp) {
    finished_ = graph_.frontierCount() == 0;
    OMNITOPO_ENSURES("EXPL-1", finished_);
    trajectory_ = prefix;
    dropTarget();
  } else if (local_) {
    guide_.clear();
    for (NodeId id : gp->path.nodes) guide_.push_back(reachableByLocal(graph_.find(id)->position_W));
    target_ = gp->target;
    invalid_streak_ = 0;
    blocked_streak_ = 0;
    // The first leg is the one nearest the vehicle (the path starts at the planning origin, which may lie
    // behind it); later ones are passed in order.
    guide_next_ = firstNextNode(guide_, position);
    progress_best_ = remainingFrom(guide_, position, guide_next_);
    progress_time_ = t;
    out.command.replanned = true;
    planLocal(frame, t, out);
    OMNITOPO_ENSURES("EXPL-4", (trajectory_.position(t) - expected_p).norm() < 1e-6 &&
                                   (trajectory_.velocity(t) - expected_v).norm() < 1e-6);
    return;
  } else {
    std::vector<Vec3> points{prefix.endPosition()};
    std::vector<NodeId> nodes{NodeId{}};
    for (NodeId id : gp->path.nodes) {
      const Vec3& p = graph_.find(id)->position_W;
      if ((p - points.back()).norm() > 1e-9) {
        points.push_back(p);
        nodes.push_back(id);
      } else if (points.size() == 1) {
        nodes[0] = id;  // the vehicle stands on the path's first node
      }
    }
    if (cfg_.fly_through_nodes) {
      // A point between samples step apart is within step / 2 of one whose corridor disc is free: half the
      // room the corridor leaves beyond the body is left.
      const double step = cfg_.graph.visibility.corridor_half_width - cfg_.blocked_half_width;
      const std::vector<std::size_t> stops = flownStops(graph_, points, nodes, blocked_edges_, step);
      stats_.nodes_flown_through += points.size() - stops.size();
      std::vector<Vec3> stop_points;
      std::vector<NodeId> stop_nodes;
      for (std::size_t k : stops) {
        stop_points.push_back(points[k]);
        stop_nodes.push_back(nodes[k]);
      }
      points = std::move(stop_points);
      nodes = std::move(stop_nodes);
    }
    plan_origin_ = nodes[0];
    auto local = Trajectory::restToRest(points, prefix.endTime(), cfg_.v_max, cfg_.a_max);
    plan_start_ = prefix.endTime();
    OMNITOPO_ENSURES("EXPL-4", local.ok());
    trajectory_ = prefix.then(local.value());
    OMNITOPO_ENSURES("EXPL-4", (trajectory_.position(t) - expected_p).norm() < 1e-9 &&
                                   (trajectory_.velocity(t) - expected_v).norm() < 1e-9);
    // Rest times of the new part are the arrivals at points[1..], in order.
    std::size_t k = 1;
    for (const Arc& a : local.value().arcs())
      if (a.a < 0.0 && k < nodes.size()) arrivals_.push_back({a.t_start + a.duration, nodes[k++]});
    target_ = gp->target;
    invalid_streak_ = 0;
    blocked_streak_ = 0;
    guide_ = points;
    progress_best_ = remainingAlong(guide_, position).first;
    progress_time_ = t;
  }
  out.command.replanned = true;
  out.timing.local_traj_ms = (clock_() - t2) * 1e3;
}

Result<Step> Explorer::step(const Frame& frame) {
  const double t_begin = clock_();
  if (!frame.T_W_B.matrix().allFinite()) return Error{"pose is not finite", "frame.T_W_B"};
  if (!std::isfinite(frame.stamp_s) || frame.stamp_s <= last_stamp_)
    return Error{"stamps must be finite and increase", "frame.stamp_s"};
  auto described = makeDescriptor(frame.points_B, frame.T_W_B.linear(), cfg_.graph.descriptor);
  if (!described.ok()) return described.error();
  OMNITOPO_EXPECTS("EXPL-5", frame.stamp_s > last_stamp_);
  last_stamp_ = frame.stamp_s;
  ++stats_.iterations;
  const double t = frame.stamp_s;
  const Vec3 position = frame.T_W_B.translation();
  const Descriptor& D = described.value().descriptor;
  last_descriptor_bytes_ = D.bytes();

  Step out;
  bool need_plan = false;
  std::optional<Descriptor> band;  // the body-band descriptor, made once when a check needs it
  if (!graph_.start().valid()) {
    auto r = graph_.addStart(position, D);
    if (!r.ok()) return r.error();
    current_ = graph_.start();
    need_plan = true;
  } else if (target_.valid()) {
    const Node* goal = graph_.find(target_);
    OMNITOPO_EXPECTS("EXPL-2", goal != nullptr && goal->type == NodeType::Frontier);
    const double dist = (visit_point_.value_or(goal->position_W) - position).head<2>().norm();
    const bool at_rest = t >= trajectory_.endTime() || trajectory_.velocity(t).norm() < 1e-9;
    if ((dist <= cfg_.reach_radius || visit_at_rest_) && at_rest) {
      const float near = *std::min_element(D.ranges().begin(), D.ranges().end());
      const bool clean = near >= cfg_.graph.visibility.corridor_half_width;
      std::optional<Vec3> clearer;
      if ((clean || visit_waits_ >= cfg_.visit_wait_frames) && !visit_point_ && near < cfg_.visit_clearance)
        clearer = clearerVisitPoint(D, position);
      if (!clean && visit_waits_ < cfg_.visit_wait_frames) {
        ++visit_waits_;
        ++stats_.visit_waits;
      } else if (clearer) {
        // Once per target: the step's end is where it is visited, whatever that frame shows.
        visit_point_ = clearer;
        visit_at_rest_ = false;
        ++stats_.visit_steps;
        flyTo(frame, *clearer, t, out);
      } else {
        OMNITOPO_EXPECTS("EXPL-4", clean || visit_waits_ >= cfg_.visit_wait_frames);
        OMNITOPO_EXPECTS("EXPL-4", dist <= cfg_.reach_radius || visit_at_rest_);
        auto r = graph_.visit(target_, position, D);
        if (!r.ok()) return r.error();
        ++stats_.visits;
        current_ = target_;
        attempts_.erase(target_);
        dropTarget();
        need_plan = true;
      }
    } else {
      if (const NodeId passed = lastPassedWaypoint(t); passed.valid()) current_ = passed;
      if (local_) guide_next_ = passNodes(guide_, position, guide_next_);
      if (onFinalLeg(t) && dist < cfg_.correction_range && !visit_at_rest_) {
        if (!band) band = bandDescriptor(frame);
        auto check = graph_.checkTarget(target_, position, *band);
        OMNITOPO_ENSURES("EXPL-2", check.ok());
        invalid_streak_ = check.value() == TargetCheck::Invalid ? invalid_streak_ + 1 : 0;
        if (invalid_streak_ >= cfg_.correction_confirmations && cfg_.correction_visits) {
          // Removed, the frontier would take with it the candidates its spacing kept out (a tunnel's mouth, seen
          // 4.4 m off past a corner: tunnel seed 1, 35 % coverage); the view from here replaces it.
          ++stats_.correction_visits;
          stopToVisit(t, out);
        } else if (invalid_streak_ >= cfg_.correction_confirmations) {
          const Status s = graph_.removeFrontier(target_);
          OMNITOPO_ENSURES("EXPL-2", s.ok());
          ++stats_.removed_by_correction;
          attempts_.erase(target_);
          dropTarget();
          need_plan = true;
        }
      }
      if (!need_plan) {
        const double remaining =
            local_ ? remainingFrom(guide_, position, guide_next_) : remainingAlong(guide_, position).first;
        if (remaining < progress_best_ - 0.05) {
          progress_best_ = remaining;
          progress_time_ = t;
        }
        const std::optional<double> clear_ahead =
            local_ || visit_at_rest_ ? std::nullopt : blockedAhead(frame, band, position, t);
        blocked_streak_ = clear_ahead ? blocked_streak_ + 1 : 0;
        if (t - progress_time_ > cfg_.progress_timeout_s) {
          failAttempt(target_);
          need_plan = true;
        } else if (cfg_.blocked_confirmations > 0 && blocked_streak_ >= cfg_.blocked_confirmations) {
          ++stats_.blocked_stops;
          const double short_of_target = (goal->position_W - position).norm() - *clear_ahead;
          if (onFinalLeg(t) && short_of_target <= cfg_.blocked_visit_margin) {
            // The block stands at the target (a corner its own leg grazes): a view from just short of it is what
            // the frontier asks for, and blocking the leg could cut off the frontier's only edge for good.
            ++stats_.blocked_visits;
            stopToVisit(t, out);
          } else {
            avoidLegAt(t);
            failAttempt(target_);
            need_plan = true;
          }
        } else if (at_rest && t > trajectory_.endTime() + cfg_.attempt_grace_s) {
          failAttempt(target_);
          need_plan = true;
        } else if (local_ && !visit_at_rest_) {
          planLocal(frame, t, out);  // every frame: keep the certified plan, or re-plan around new depth
        }
      }
    }
  } else if (!finished_) {
    need_plan = true;
  }
  out.timing.map_update_ms = (clock_() - t_begin) * 1e3 - out.timing.local_traj_ms;  // less the per-frame local plan
  if (need_plan) plan(frame, D, position, t, out);
  out.command.trajectory = trajectory_;
  out.command.finished = finished_;
  OMNITOPO_ENSURES("EXPL-1", !finished_ || graph_.frontierCount() == 0);
  if (graph_.revision() != graph_bytes_revision_) {
    graph_bytes_ = graph_.bytes();
    graph_bytes_revision_ = graph_.revision();
  }
  out.memory.graph = graph_bytes_ + blocked_edges_.bytes();
  out.memory.local_grid = last_descriptor_bytes_ + trajectory_.bytes() + arrivals_.capacity() * sizeof(arrivals_[0]) +
                          (guide_.capacity() + local_guide_.capacity()) * sizeof(Vec3) + (local_ ? local_->bytes() : 0);
  out.timing.total_ms = (clock_() - t_begin) * 1e3;
  return out;
}

}  // namespace omnitopo::planner
