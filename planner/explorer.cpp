#include "omnitopo/planner/explorer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace omnitopo::planner {

namespace {
std::string formatPoint(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return buf;
}
}  // namespace

Explorer::Explorer(const ExplorerConfig& cfg, const VehicleLimits& limits, TopoGraph graph,
                   std::unique_ptr<Motion> motion, std::function<double()> clock)
    : cfg_(cfg), limits_(limits), graph_(std::move(graph)), clock_(std::move(clock)), motion_(std::move(motion)) {}

Result<Explorer> Explorer::create(const ExplorerConfig& cfg, const VehicleLimits& limits,
                                  std::function<double()> clock) {
  if (Status s = cfg.validate(limits); !s) return s.error();
  if (!clock) return Error{"a clock is needed to time the modules", "explorer.clock"};
  auto g = TopoGraph::create(cfg.graph);
  if (!g.ok()) return g.error();
  auto motion = makeMotion(cfg, limits, clock);
  if (!motion.ok()) return motion.error();
  return Explorer(cfg, limits, std::move(g).value(), std::move(motion).value(), std::move(clock));
}

void Explorer::fire(Event event) { phase_ = transition(phase_, event); }

Descriptor Explorer::bandDescriptor(const Frame& frame) const {
  // The vehicle's own height band, not the graph's: what passes over or under the body is no block.
  DescriptorConfig band = cfg_.graph.descriptor;
  band.height = cfg_.blocked_height;
  auto described = makeDescriptor(frame.points_B, frame.T_W_B.linear(), band);
  OMNITOPO_ENSURES("EXPL-3", described.ok());
  return std::move(described).value().descriptor;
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
  visit_point_.reset();
}

std::optional<Vec3> Explorer::clearerPoint(const Descriptor& D, const Vec3& position) const {
  const std::optional<Vec3> p = clearerVisitPoint(D, position, cfg_.visit_clearance);
  if (!p) return std::nullopt;
  const Vec3 q = motion_->reachable(*p);
  if (cfg_.graph.bounds && !cfg_.graph.bounds->contains(q)) return std::nullopt;
  return q;
}

void Explorer::stopToVisit(double t, Step& out) {
  blocked_streak_ = 0;
  invalid_streak_ = 0;
  motion_->brake(t);
  ++stats_.brakes_to_visit;
  out.command.replanned = true;
  fire(Event::StopToVisit);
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
  fire(Event::AttemptFailed);
}

void Explorer::reopen() {
  auto r = graph_.reopen();
  OMNITOPO_ENSURES("EXPL-1", r.ok());
  ++stats_.opening_checks;
  stats_.openings_found += r.value().openings;
  stats_.reopened += r.value().added.size();
}

void Explorer::plan(const Frame& frame, const Descriptor& D, const Vec3& position, double t, Step& out) {
  OMNITOPO_EXPECTS("EXPL-8", phase_ == Phase::Replan);
  const double t1 = clock_();
  current_ = planningOrigin(D, position);
  ++stats_.replans;
  // The new plan continues from the commanded state (EXPL-4: no jump).
  const Trajectory& flown = motion_->trajectory();
  const bool moving = flown.velocity(t).norm() > 0.0;
  const Vec3 expected_p = moving ? flown.position(t) : position;
  const Vec3 expected_v = moving ? flown.velocity(t) : Vec3::Zero();
  atsp::Options opt;
  opt.now_s = clock_;
  std::optional<GlobalPlan> gp;
  bool looked = false;  // for openings, after the last frontier went
  // Twice at most: frontiers cut off by blocked edges are removed, then the openings are looked for once more.
  for (int round = 0; round < 2 && !gp; ++round) {
    if (graph_.frontierCount() == 0 && cfg_.graph.openings.enabled) {
      reopen();
      looked = true;
    }
    if (graph_.frontierCount() == 0) break;
    gp = planGlobal(graph_, current_, {}, cfg_.global, opt, blocked_edges_);
    if (gp) break;
    // Every frontier left is cut off by blocked edges (EXPL-3): unreachable, removed and counted.
    for (NodeId f : graph_.frontierIds()) {
      const Status s = graph_.removeFrontier(f);
      OMNITOPO_ENSURES("EXPL-3", s.ok());
      ++stats_.unreachable_removed;
      attempts_.erase(f);
    }
  }
  out.timing.global_path_ms = (clock_() - t1) * 1e3;
  if (gp && gp->used_atsp) ++stats_.atsp_calls;
  out.command.replanned = true;
  if (!gp) {
    OMNITOPO_ENSURES("EXPL-1", graph_.frontierCount() == 0 && (looked || !cfg_.graph.openings.enabled));
    motion_->halt(position, t);
    dropTarget();
    fire(Event::NothingLeft);
    return;
  }
  motion_->follow(frame, graph_, gp->path.nodes, blocked_edges_, gp->target, t, out, stats_);
  OMNITOPO_ENSURES("EXPL-4", (motion_->trajectory().position(t) - expected_p).norm() < 1e-6 &&
                                 (motion_->trajectory().velocity(t) - expected_v).norm() < 1e-6);
  target_ = gp->target;
  invalid_streak_ = 0;
  blocked_streak_ = 0;
  progress_ = Progress{motion_->remaining(position), t};
  fire(Event::Planned);
}

Status Explorer::fly(const Frame& frame, const Descriptor& D, const BandDescriptor& band, double t, Step& out) {
  const Vec3 position = frame.T_W_B.translation();
  const Node* goal = graph_.find(target_);
  OMNITOPO_EXPECTS("EXPL-2", goal != nullptr && goal->type == NodeType::Frontier);
  const Trajectory& flown = motion_->trajectory();
  const bool braking_to_visit = phase_ == Phase::BrakingToVisit;
  const double dist = (visit_point_.value_or(goal->position_W) - position).head<2>().norm();
  const bool at_rest = t >= flown.endTime() || flown.velocity(t).norm() < 1e-9;

  // At the visit point: wait for a clean frame, move the visit away from near returns once, or visit (EXPL-4).
  const VisitRules rules{cfg_.reach_radius, cfg_.graph.visibility.corridor_half_width, cfg_.visit_wait_frames,
                         cfg_.visit_clearance};
  const VisitSituation here{dist,
                            at_rest,
                            braking_to_visit,
                            *std::min_element(D.ranges().begin(), D.ranges().end()),
                            visit_waits_,
                            visit_point_.has_value()};
  const std::optional<Vec3> clearer = seeksClearerPoint(here, rules) ? clearerPoint(D, position) : std::nullopt;
  switch (decideVisit(here, rules, clearer.has_value())) {
    case VisitAction::Wait:
      ++visit_waits_;
      ++stats_.visit_waits;
      fire(Event::Waited);
      return Ok{};
    case VisitAction::StepAside:
      // Once per target: the step's end is where it is visited, whatever that frame shows.
      visit_point_ = clearer;
      ++stats_.visit_steps;
      OMNITOPO_EXPECTS("EXPL-4", flown.velocity(t).norm() < 1e-9);
      motion_->flyTo(frame, *clearer, target_, t, out, stats_);
      out.command.replanned = true;
      progress_ = Progress{motion_->remaining(position), t};
      fire(Event::SteppedAside);
      return Ok{};
    case VisitAction::Visit: {
      auto r = graph_.visit(target_, position, D);
      if (!r.ok()) return r.error();
      ++stats_.visits;
      current_ = target_;
      attempts_.erase(target_);
      dropTarget();
      fire(Event::Visited);
      return Ok{};
    }
    case VisitAction::NotThere: break;
  }

  // On the way.
  if (const NodeId passed = motion_->advance(graph_, position, t); passed.valid()) current_ = passed;
  const bool final_leg = motion_->onFinalLeg(t);
  if (checksTarget(final_leg, dist, cfg_.correction_range, braking_to_visit)) {
    auto check = graph_.checkTarget(target_, position, band());
    OMNITOPO_ENSURES("EXPL-2", check.ok());
    invalid_streak_ = check.value() == TargetCheck::Invalid ? invalid_streak_ + 1 : 0;
    switch (decideCorrection(invalid_streak_, cfg_.correction_confirmations, cfg_.correction_visits)) {
      case CorrectionAction::StopToVisit:
        // Removed, the frontier would take with it the candidates its spacing kept out; the view from where the
        // vehicle comes to rest replaces it.
        ++stats_.correction_visits;
        stopToVisit(t, out);
        break;
      case CorrectionAction::Remove: {
        const Status s = graph_.removeFrontier(target_);
        OMNITOPO_ENSURES("EXPL-2", s.ok());
        ++stats_.removed_by_correction;
        attempts_.erase(target_);
        dropTarget();
        fire(Event::TargetRemoved);
        return Ok{};
      }
      case CorrectionAction::Keep: break;
    }
  }
  progress_ = updateProgress(progress_, motion_->remaining(position), t);
  const std::optional<double> clear_ahead =
      phase_ == Phase::BrakingToVisit ? std::nullopt : motion_->blockedAhead(band, graph_, position, t);
  blocked_streak_ = clear_ahead ? blocked_streak_ + 1 : 0;
  const FlightSituation flight{t,
                               progress_.since_s,
                               at_rest,
                               motion_->trajectory().endTime(),
                               blocked_streak_,
                               final_leg,
                               clear_ahead ? (goal->position_W - position).norm() - *clear_ahead : 0.0};
  const FlightRules attempt{cfg_.progress_timeout_s, cfg_.blocked_confirmations, cfg_.blocked_visit_margin,
                            cfg_.attempt_grace_s};
  switch (decideFlight(flight, attempt)) {
    case FlightAction::NoProgress:
    case FlightAction::EndedShort: failAttempt(target_); break;
    case FlightAction::BlockedAtTarget:
      // The block stands at the target (a corner its own leg grazes): a view from just short of it is what the
      // frontier asks for, and blocking the leg could cut off the frontier's only edge for good.
      ++stats_.blocked_stops;
      ++stats_.blocked_visits;
      stopToVisit(t, out);
      break;
    case FlightAction::BlockedLeg:
      ++stats_.blocked_stops;
      if (const auto leg = motion_->legAt(t)) blocked_edges_.insert(leg->first, leg->second);
      stats_.blocked_edges = blocked_edges_.size();
      failAttempt(target_);
      break;
    case FlightAction::Continue:
      if (phase_ == Phase::Flying) motion_->refine(frame, t, out, stats_);
      break;
  }
  return Ok{};
}

Result<Step> Explorer::step(const Frame& frame) {
  const double t_begin = clock_();
  if (!frame.T_W_B.matrix().allFinite()) return Error{"pose is not finite", "frame.T_W_B"};
  if (cfg_.graph.bounds && !cfg_.graph.bounds->contains(frame.T_W_B.translation()))
    return Error{"the vehicle at " + formatPoint(frame.T_W_B.translation()) + " is outside the flight bounds " +
                     formatPoint(cfg_.graph.bounds->min) + " - " + formatPoint(cfg_.graph.bounds->max),
                 "frame.T_W_B"};
  if (!std::isfinite(frame.stamp_s) || frame.stamp_s <= last_stamp_)
    return Error{"stamps must be finite and increase", "frame.stamp_s"};
  auto described = makeDescriptor(frame.points_B, frame.T_W_B.linear(), cfg_.graph.descriptor);
  if (!described.ok()) return described.error();
  OMNITOPO_EXPECTS("EXPL-5", frame.stamp_s > last_stamp_ &&
                                 (!cfg_.graph.bounds || cfg_.graph.bounds->contains(frame.T_W_B.translation())));
  last_stamp_ = frame.stamp_s;
  ++stats_.iterations;
  const double t = frame.stamp_s;
  const Vec3 position = frame.T_W_B.translation();
  const Descriptor& D = described.value().descriptor;
  last_descriptor_bytes_ = D.bytes();

  Step out;
  std::optional<Descriptor> band;  // the body-band descriptor, made once when a check needs it
  const BandDescriptor bandOnce = [&]() -> const Descriptor& {
    if (!band) band = bandDescriptor(frame);
    return *band;
  };
  switch (phase_) {
    case Phase::Start: {
      auto r = graph_.addStart(position, D);
      if (!r.ok()) return r.error();
      current_ = graph_.start();
      fire(Event::Started);
      break;
    }
    case Phase::Flying:
    case Phase::BrakingToVisit:
      if (Status s = fly(frame, D, bandOnce, t, out); !s) return s.error();
      break;
    case Phase::Replan:
    case Phase::Finished: break;
  }
  out.timing.map_update_ms = (clock_() - t_begin) * 1e3 - out.timing.local_traj_ms;  // less the per-frame local plan
  if (phase_ == Phase::Replan) plan(frame, D, position, t, out);
  const bool finished = phase_ == Phase::Finished;
  out.command.trajectory = motion_->trajectory();
  out.command.finished = finished;
  OMNITOPO_ENSURES("EXPL-1", !finished || graph_.frontierCount() == 0);
  if (graph_.revision() != graph_bytes_revision_) {
    graph_bytes_ = graph_.bytes();
    graph_bytes_revision_ = graph_.revision();
  }
  out.memory.graph = graph_bytes_ + blocked_edges_.bytes();
  out.memory.local_grid = last_descriptor_bytes_ + motion_->bytes();
  out.timing.total_ms = (clock_() - t_begin) * 1e3;
  return out;
}

}  // namespace omnitopo::planner
