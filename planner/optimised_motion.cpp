#include "omnitopo/planner/optimised_motion.h"

#include <algorithm>

#include "omnitopo/planner/guide_progress.h"

namespace omnitopo::planner {

OptimisedMotion::OptimisedMotion(const ExplorerConfig& cfg, const VehicleLimits& limits, LocalPlanner local,
                                 std::function<double()> clock)
    : Motion(limits, std::move(clock)), cfg_(cfg), local_(std::move(local)) {}

void OptimisedMotion::follow(const Frame& frame, const TopoGraph& graph, const std::vector<NodeId>& path,
                             const EdgeSet& /*blocked*/, NodeId /*target*/, double t, Step& out, ExplorerStats& stats) {
  guide_.clear();
  for (NodeId id : path) guide_.push_back(reachable(graph.find(id)->position_W));
  // The first leg is the one nearest the vehicle (the path starts at the planning origin, which may lie behind
  // it); later ones are passed in order.
  guide_next_ = firstNextNode(guide_, frame.T_W_B.translation());
  planLocal(frame, t, out, stats);
}

void OptimisedMotion::flyTo(const Frame& frame, const Vec3& p, NodeId /*target*/, double t, Step& out,
                            ExplorerStats& stats) {
  guide_.assign(1, p);
  guide_next_ = 0;
  planLocal(frame, t, out, stats);
}

NodeId OptimisedMotion::advance(const TopoGraph& /*graph*/, const Vec3& position, double /*t*/) {
  guide_next_ = passNodes(guide_, position, guide_next_);
  return NodeId{};
}

bool OptimisedMotion::onFinalLeg(double /*t*/) const { return guide_next_ + 1 >= guide_.size(); }

double OptimisedMotion::remaining(const Vec3& position) const { return remainingFrom(guide_, position, guide_next_); }

std::optional<double> OptimisedMotion::blockedAhead(const BandDescriptor& /*band*/, const TopoGraph& /*graph*/,
                                                    const Vec3& /*position*/, double /*t*/) const {
  return std::nullopt;
}

std::optional<std::pair<NodeId, NodeId>> OptimisedMotion::legAt(double /*t*/) const { return std::nullopt; }

void OptimisedMotion::refine(const Frame& frame, double t, Step& out, ExplorerStats& stats) {
  planLocal(frame, t, out, stats);  // every frame: keep the certified plan, or re-plan around new depth
}

Vec3 OptimisedMotion::reachable(const Vec3& p_W) const {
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

std::size_t OptimisedMotion::bytes() const {
  return trajectory_.bytes() + (guide_.capacity() + local_guide_.capacity()) * sizeof(Vec3) + local_.bytes();
}

void OptimisedMotion::planLocal(const Frame& frame, double t, Step& out, ExplorerStats& stats) {
  const double t0 = clock_();
  ++stats.local_plans;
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
  auto r = local_.plan(frame, state, local_guide_, true, bounds);
  // The frame and the guide were checked already: an Error here is a bug, not bad data.
  OMNITOPO_ENSURES("EXPL-6", r.ok());
  const LocalPlan& lp = r.value();
  const LocalPlanStats& st = lp.stats;
  OMNITOPO_ENSURES("EXPL-6", lp.certificate.ok || st.fallback != Fallback::None);
  if (!st.fast_path) ++stats.local_replans;
  if (st.used_rrt) ++stats.rrt_uses;
  if (st.failed) ++stats.optimiser_failures;
  if (st.fallback == Fallback::Follower) ++stats.fallback_follower;
  if (st.fallback == Fallback::Stop) ++stats.fallback_stop;
  if (st.fallback == Fallback::Escape) ++stats.fallback_escape;
  if (lp.certificate.ok) {
    stats.certified_max_speed = std::max(stats.certified_max_speed, lp.certificate.max_speed);
    stats.certified_max_acc = std::max(stats.certified_max_acc, lp.certificate.max_acc);
    stats.certified_min_clearance_m = std::min(stats.certified_min_clearance_m, lp.certificate.min_clearance_m);
  }
  trajectory_ = lp.trajectory;
  out.command.replanned = out.command.replanned || !st.fast_path;
  out.timing.local_traj_ms += (clock_() - t0) * 1e3;
}

}  // namespace omnitopo::planner
