#pragma once
// The default motion (spec/planner.md EXPL-6): the local planner (planner/local) called on the frame that makes a
// plan and on every later frame of the flight, along the node path from the node it flies to next on to the
// target, each node moved to where the planner can come to rest. It flies exactly what the planner returns: a
// certified trajectory, or the planner's stated fallback.

#include <vector>

#include "omnitopo/planner/local/local_planner.h"
#include "omnitopo/planner/motion.h"

namespace omnitopo::planner {

/// The optimised local planner behind the Motion interface.
class OptimisedMotion final : public Motion {
 public:
  /// Precondition: cfg.validate(limits) is ok and local was made from cfg.local and limits.
  OptimisedMotion(const ExplorerConfig& cfg, const VehicleLimits& limits, LocalPlanner local,
                  std::function<double()> clock);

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
  Vec3 reachable(const Vec3& p_W) const override;
  std::size_t bytes() const override;
  void saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;

 private:
  // One local planner call from the commanded state along the rest of the guide; counts it and its certificate.
  void planLocal(const Frame& frame, double t, Step& out, ExplorerStats& stats);

  ExplorerConfig cfg_;
  LocalPlanner local_;
  std::vector<Vec3> guide_;        // the node path to the target, world frame, each node where the planner can rest
  std::size_t guide_next_ = 0;     // the guide node the vehicle flies to next (passNodes)
  std::vector<Vec3> local_guide_;  // what the local planner is given: the vehicle, then guide_[guide_next_..]
};

}  // namespace omnitopo::planner
