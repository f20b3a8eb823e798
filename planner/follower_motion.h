#pragma once
// The reference motion (spec/planner.md EXPL-3, EXPL-7): rest-to-rest straight segments through the nodes of the
// path it cannot fly through (flownStops), each piece time-optimal under the vehicle's limits, with a blocked-ahead
// check of the straight piece being flown against every frame. Nothing here is certified against a grid: the
// follower trusts what the graph's waypoints saw and stops when a frame shows the way blocked.

#include <utility>
#include <vector>

#include "omnitopo/planner/motion.h"

namespace omnitopo::planner {

/// The segment follower behind the Motion interface.
class FollowerMotion final : public Motion {
 public:
  /// Precondition: cfg.validate(limits) is ok.
  FollowerMotion(const ExplorerConfig& cfg, const VehicleLimits& limits, std::function<double()> clock);

  void follow(const Frame& frame, const TopoGraph& graph, const std::vector<NodeId>& path, const EdgeSet& blocked,
              NodeId target, double t, Step& out, ExplorerStats& stats) override;
  void flyTo(const Frame& frame, const Vec3& p, NodeId target, double t, Step& out, ExplorerStats& stats) override;
  NodeId advance(const TopoGraph& graph, const Vec3& position, double t) override;
  bool onFinalLeg(double t) const override;
  double remaining(const Vec3& position) const override;
  std::optional<double> blockedAhead(const BandDescriptor& band, const TopoGraph& graph, const Vec3& position,
                                     double t) const override;
  std::optional<std::pair<NodeId, NodeId>> legAt(double t) const override;
  void refine(const Frame& frame, double t, Step& out, ExplorerStats& stats) override;
  Vec3 reachable(const Vec3& p_W) const override { return p_W; }
  std::size_t bytes() const override;
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;

 private:
  ExplorerConfig cfg_;
  std::vector<Vec3> stops_;                          // where the trajectory comes to rest, from the plan's start
  std::vector<std::pair<double, NodeId>> arrivals_;  // when the trajectory comes to rest at each path node
  NodeId plan_origin_;                               // the node the plan starts on (invalid: between nodes)
  NodeId target_;
  double plan_start_ = -1e300;  // when the plan's own pieces start (after braking)
};

}  // namespace omnitopo::planner
