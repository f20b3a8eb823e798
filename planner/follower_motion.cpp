#include "omnitopo/planner/follower_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "omnitopo/core/segment.h"
#include "omnitopo/planner/path_shortcut.h"

namespace omnitopo::planner {

namespace {

// The rest of a polyline from its point nearest p: that distance plus the length after it.
double remainingAlong(const std::vector<Vec3>& line, const Vec3& p) {
  if (line.size() < 2) return line.empty() ? 0.0 : (line.front() - p).norm();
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
  return best + rest;
}

}  // namespace

FollowerMotion::FollowerMotion(const ExplorerConfig& cfg, const VehicleLimits& limits, std::function<double()> clock)
    : Motion(limits, std::move(clock)), cfg_(cfg) {}

void FollowerMotion::follow(const Frame& frame, const TopoGraph& graph, const std::vector<NodeId>& path,
                            const EdgeSet& blocked, NodeId target, double t, Step& out, ExplorerStats& stats) {
  const double t0 = clock_();
  const Vec3 position = frame.T_W_B.translation();
  arrivals_.clear();
  // Continue from the current state: brake first if the vehicle is moving (EXPL-4: no velocity jump).
  const bool moving = trajectory_.velocity(t).norm() > 0.0;
  const Trajectory prefix = moving ? trajectory_.brakeAt(t, limits_.a_max) : Trajectory::hold(position, t);
  const Vec3 expected_p = moving ? trajectory_.position(t) : position;
  const Vec3 expected_v = moving ? trajectory_.velocity(t) : Vec3::Zero();
  std::vector<Vec3> points{prefix.endPosition()};
  std::vector<NodeId> nodes{NodeId{}};
  for (NodeId id : path) {
    const Vec3& p = graph.find(id)->position_W;
    if ((p - points.back()).norm() > 1e-9) {
      points.push_back(p);
      nodes.push_back(id);
    } else if (points.size() == 1) {
      nodes[0] = id;  // the vehicle stands on the path's first node
    }
  }
  if (cfg_.fly_through_nodes) {
    // A point between samples step apart is within step / 2 of one whose corridor disc is free: half the room the
    // corridor leaves beyond the body is left.
    const double step = cfg_.graph.visibility.corridor_half_width - limits_.radius;
    const std::vector<std::size_t> stops = flownStops(graph, points, nodes, blocked, step);
    stats.nodes_flown_through += points.size() - stops.size();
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
  auto local = Trajectory::restToRest(points, prefix.endTime(), limits_.v_max, limits_.a_max);
  plan_start_ = prefix.endTime();
  OMNITOPO_ENSURES("EXPL-4", local.ok());
  trajectory_ = prefix.then(local.value());
  OMNITOPO_ENSURES("EXPL-4", (trajectory_.position(t) - expected_p).norm() < 1e-9 &&
                                 (trajectory_.velocity(t) - expected_v).norm() < 1e-9);
  // Rest times of the new part are the arrivals at points[1..], in order.
  std::size_t k = 1;
  for (const Arc& a : local.value().arcs())
    if (a.a < 0.0 && k < nodes.size()) arrivals_.push_back({a.t_start + a.duration, nodes[k++]});
  target_ = target;
  stops_ = points;
  out.timing.local_traj_ms += (clock_() - t0) * 1e3;
}

void FollowerMotion::flyTo(const Frame& frame, const Vec3& p, NodeId target, double t, Step& out,
                           ExplorerStats& /*stats*/) {
  const double t0 = clock_();
  const Vec3 position = frame.T_W_B.translation();
  arrivals_.clear();
  auto leg = Trajectory::restToRest({position, p}, t, limits_.v_max, limits_.a_max);
  OMNITOPO_ENSURES("EXPL-4", leg.ok());
  trajectory_ = std::move(leg).value();
  plan_start_ = t;
  plan_origin_ = NodeId{};
  target_ = target;
  arrivals_.push_back({trajectory_.endTime(), target_});
  stops_ = {position, p};
  out.timing.local_traj_ms += (clock_() - t0) * 1e3;
}

NodeId FollowerMotion::advance(const TopoGraph& graph, const Vec3& /*position*/, double t) {
  NodeId passed;
  for (const auto& [time, id] : arrivals_) {
    if (time > t) break;
    const Node* n = graph.find(id);
    if (n && n->type == NodeType::Waypoint) passed = id;
  }
  return passed;
}

bool FollowerMotion::onFinalLeg(double t) const {
  return !arrivals_.empty() && arrivals_.back().second == target_ &&
         (arrivals_.size() == 1 || arrivals_[arrivals_.size() - 2].first <= t);
}

double FollowerMotion::remaining(const Vec3& position) const { return remainingAlong(stops_, position); }

std::optional<double> FollowerMotion::blockedAhead(const BandDescriptor& band, const TopoGraph& graph,
                                                   const Vec3& position, double t) const {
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
  const Descriptor& D = band();  // only now: most frames are at rest or braking
  VisibilityConfig corridor = cfg_.graph.visibility;
  corridor.rule = SightRule::Corridor;
  corridor.corridor_half_width = limits_.radius;
  const Vec3 dir = v.normalized();
  const auto blockedTo = [&](double range) {
    return sightLine(D, graph.geometry(), position, position + range * dir, cfg_.graph.descriptor.height, corridor) ==
           Sight::BlockedByObstacle;
  };
  if (!blockedTo(ahead)) return std::nullopt;
  double lo = 0.0, hi = ahead;
  while (hi - lo > 0.01) {
    const double m = 0.5 * (lo + hi);
    (blockedTo(m) ? hi : lo) = m;
  }
  return lo;
}

std::optional<std::pair<NodeId, NodeId>> FollowerMotion::legAt(double t) const {
  const auto end = std::find_if(arrivals_.begin(), arrivals_.end(), [&](const auto& a) { return a.first >= t; });
  if (end == arrivals_.end()) return std::nullopt;
  const NodeId from = end == arrivals_.begin() ? plan_origin_ : std::prev(end)->second;
  if (!from.valid() || from == end->second) return std::nullopt;
  return std::make_pair(from, end->second);
}

void FollowerMotion::refine(const Frame& /*frame*/, double /*t*/, Step& /*out*/, ExplorerStats& /*stats*/) {}

std::size_t FollowerMotion::bytes() const {
  return trajectory_.bytes() + arrivals_.capacity() * sizeof(arrivals_[0]) + stops_.capacity() * sizeof(Vec3);
}

}  // namespace omnitopo::planner
