// The explorer's checkpoint state (spec/checkpoint.md CKPT-3): every member a later step() reads, so that a resumed
// run decides what the uninterrupted one decided. Only the config, the limits and the clock are not written: the
// explorer that reads the state was created from the same ones (the checkpoint's identity, CKPT-4).
#include <cmath>
#include <string>

#include "omnitopo/planner/explorer.h"

namespace omnitopo::planner {

namespace {
// A new counter must be checkpointed too: the size check fails when one is added without this list.
constexpr std::size_t kStatsCounts = 24, kStatsFigures = 3;
static_assert(sizeof(ExplorerStats) == kStatsCounts * sizeof(std::size_t) + kStatsFigures * sizeof(double));

template <class F>
void eachStat(ExplorerStats& s, const F& f) {
  for (std::size_t* c : {&s.iterations,
                         &s.visits,
                         &s.visit_waits,
                         &s.visit_steps,
                         &s.replans,
                         &s.atsp_calls,
                         &s.removed_by_correction,
                         &s.correction_visits,
                         &s.unreachable_removed,
                         &s.opening_checks,
                         &s.openings_found,
                         &s.reopened,
                         &s.blocked_stops,
                         &s.blocked_edges,
                         &s.blocked_visits,
                         &s.brakes_to_visit,
                         &s.nodes_flown_through,
                         &s.local_plans,
                         &s.local_replans,
                         &s.optimiser_failures,
                         &s.fallback_follower,
                         &s.fallback_stop,
                         &s.fallback_escape,
                         &s.rrt_uses})
    f(*c);
}

void saveStats(StateWriter& out, ExplorerStats s) {
  eachStat(s, [&](std::size_t& c) { out.u64(c); });
  out.f64(s.certified_max_speed);
  out.f64(s.certified_max_acc);
  out.f64(s.certified_min_clearance_m);
}

// Where the trajectory's arcs and pieces start and end, and how fast: a loaded one must stay in the flight bounds
// (grown by a metre) below twice v_max there, or the vehicle would be sent where no plan of this explorer goes.
bool plausible(const Trajectory& t, const std::optional<Box>& bounds, double v_max) {
  Box grown;
  if (bounds) grown = Box{bounds->min - Vec3::Constant(1.0), bounds->max + Vec3::Constant(1.0)};
  const auto ok = [&](const Vec3& p, double speed) {
    return (!bounds || grown.contains(p)) && std::abs(speed) <= 2.0 * v_max;
  };
  if (!ok(t.startPosition(), 0.0)) return false;
  for (const Arc& a : t.arcs())
    if (!ok(a.origin, a.v0) || !ok(a.end(), a.speed(a.duration))) return false;
  for (const PolyPiece& p : t.pieces())
    if (!ok(p.position(0.0), p.velocity(0.0).norm()) || !ok(p.end(), p.velocity(p.duration).norm())) return false;
  return true;
}

ExplorerStats loadStats(StateReader& in) {
  ExplorerStats s;
  eachStat(s, [&](std::size_t& c) { c = static_cast<std::size_t>(in.u64("explorer.stats")); });
  s.certified_max_speed = in.f64("explorer.stats.certified_max_speed");
  s.certified_max_acc = in.f64("explorer.stats.certified_max_acc");
  s.certified_min_clearance_m = in.f64("explorer.stats.certified_min_clearance_m");
  return s;
}
}  // namespace

void Explorer::saveState(StateWriter& out) const {
  out.u8(static_cast<std::uint8_t>(phase_));
  out.u32(current_.value);
  out.u32(target_.value);
  out.f64(progress_.best_m);
  out.f64(progress_.since_s);
  out.u64(attempts_.size());
  for (const auto& [id, n] : attempts_) {
    out.u32(id.value);
    out.u32(static_cast<std::uint32_t>(n));
  }
  blocked_edges_.saveState(out);
  out.u32(static_cast<std::uint32_t>(invalid_streak_));
  out.u32(static_cast<std::uint32_t>(blocked_streak_));
  out.u32(static_cast<std::uint32_t>(visit_waits_));
  out.flag(visit_point_.has_value());
  out.vec3(visit_point_.value_or(Vec3::Zero()));
  out.f64(last_stamp_);
  saveStats(out, stats_);
  out.u64(last_descriptor_bytes_);
  out.u64(graph_bytes_);
  out.u64(graph_bytes_revision_);
  graph_.saveState(out);
  motion_->saveState(out);
}

Status Explorer::loadState(StateReader& in) {
  const auto phase = static_cast<Phase>(in.choice("explorer.phase", 5));
  const NodeId current = NodeId{in.u32("explorer.current")}, target = NodeId{in.u32("explorer.target")};
  const Progress progress{in.f64("explorer.progress.best_m"), in.f64("explorer.progress.since_s")};
  std::map<NodeId, int> attempts;
  const std::uint64_t n_attempts = in.u64("explorer.attempts");
  if (in.ok() && n_attempts > in.remaining() / 8) in.truncated(n_attempts, 8, "explorer.attempts");
  for (std::uint64_t k = 0; k < n_attempts && in.ok(); ++k) {
    const NodeId id = NodeId{in.u32("explorer.attempts.id")};
    const std::uint32_t n = in.u32("explorer.attempts.count");
    if (in.ok() && (n == 0 || n >= static_cast<std::uint32_t>(cfg_.max_attempts) || !attempts.emplace(id, n).second))
      in.failAt("an attempt count must be in [1, max_attempts), once per node", "explorer.attempts");
  }
  EdgeSet blocked;
  blocked.loadState(in);
  const auto streak = [&](const char* what) {
    const std::uint32_t v = in.u32(what);
    if (in.ok() && v > (1u << 30)) in.failAt("out of range", what);
    return static_cast<int>(v);
  };
  const int invalid_streak = streak("explorer.invalid_streak"), blocked_streak = streak("explorer.blocked_streak"),
            visit_waits = streak("explorer.visit_waits");
  const bool has_visit_point = in.flag("explorer.visit_point");
  const Vec3 visit_point = in.finiteVec3("explorer.visit_point");
  const double last_stamp = in.f64("explorer.last_stamp");
  const ExplorerStats stats = loadStats(in);
  const std::uint64_t descriptor_bytes = in.u64("explorer.descriptor_bytes"),
                      graph_bytes = in.u64("explorer.graph_bytes"),
                      graph_bytes_revision = in.u64("explorer.graph_bytes_revision");
  if (!in.ok()) return in.error();
  auto graph = TopoGraph::loadState(in, cfg_.graph);
  if (!graph.ok()) return graph.error();
  const TopoGraph& g = graph.value();
  const Node* goal = g.find(target);
  const bool flying = phase == Phase::Flying || phase == Phase::BrakingToVisit;
  if (flying && (!goal || goal->type != NodeType::Frontier))
    return Error{"flying to node " + std::to_string(target.value) + ", which is not a live frontier (EXPL-2)",
                 "checkpoint explorer.target"};
  if (!flying && target.valid()) return Error{"a target outside a flight", "checkpoint explorer.target"};
  if ((phase == Phase::Start) != (g.nodeCount() == 0) || (phase != Phase::Start && !g.find(current)))
    return Error{"the phase, the graph and the current node disagree", "checkpoint explorer.phase"};
  if (phase == Phase::Finished && g.frontierCount() != 0)
    return Error{"finished with frontiers left (EXPL-1)", "checkpoint explorer.phase"};
  // The motion is read into a fresh one, so that a fault leaves this explorer as it was.
  auto motion = makeMotion(cfg_, limits_, clock_);
  if (!motion.ok()) return motion.error();
  motion.value()->loadState(in);
  if (!in.ok()) return in.error();
  if (!plausible(motion.value()->trajectory(), cfg_.graph.bounds, limits_.v_max))
    return Error{"the trajectory leaves the flight bounds or exceeds twice v_max", "checkpoint motion.trajectory"};
  phase_ = phase;
  current_ = current;
  target_ = target;
  progress_ = progress;
  attempts_ = std::move(attempts);
  blocked_edges_ = std::move(blocked);
  invalid_streak_ = invalid_streak;
  blocked_streak_ = blocked_streak;
  visit_waits_ = visit_waits;
  visit_point_ = has_visit_point ? std::optional<Vec3>(visit_point) : std::nullopt;
  last_stamp_ = last_stamp;
  stats_ = stats;
  last_descriptor_bytes_ = static_cast<std::size_t>(descriptor_bytes);
  graph_bytes_ = static_cast<std::size_t>(graph_bytes);
  graph_bytes_revision_ = graph_bytes_revision;
  graph_ = std::move(graph).value();
  motion_ = std::move(motion).value();
  return Ok{};
}

}  // namespace omnitopo::planner
