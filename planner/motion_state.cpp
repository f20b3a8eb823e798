// The motions' checkpoint state (spec/checkpoint.md CKPT-3): the trajectory being flown and what each motion keeps
// between frames (the follower's stops and arrivals, the optimised motion's guide and local planner), with the
// capacities the memory figures count.
#include "omnitopo/planner/follower_motion.h"
#include "omnitopo/planner/optimised_motion.h"

namespace omnitopo::planner {

namespace {
void putVec3(StateWriter& w, const Vec3& p) { w.vec3(p); }
void getVec3(StateReader& r, Vec3& p) { p = r.finiteVec3("motion.point"); }
}  // namespace

void Motion::saveState(StateWriter& out) const { trajectory_.saveState(out); }

void Motion::loadState(StateReader& in) { trajectory_.loadState(in); }

void FollowerMotion::saveState(StateWriter& out) const {
  Motion::saveState(out);
  out.vector(stops_, putVec3);
  out.vector(arrivals_, [](StateWriter& w, const std::pair<double, NodeId>& a) {
    w.f64(a.first);
    w.u32(a.second.value);
  });
  out.u32(plan_origin_.value);
  out.u32(target_.value);
  out.f64(plan_start_);
}

void FollowerMotion::loadState(StateReader& in) {
  Motion::loadState(in);
  in.vector(stops_, "follower.stops", 24, getVec3);
  in.vector(arrivals_, "follower.arrivals", 12, [](StateReader& r, std::pair<double, NodeId>& a) {
    a.first = r.finite("follower.arrival");
    a.second = NodeId{r.u32("follower.arrival")};
  });
  plan_origin_ = NodeId{in.u32("follower.plan_origin")};
  target_ = NodeId{in.u32("follower.target")};
  plan_start_ = in.f64("follower.plan_start");
}

void OptimisedMotion::saveState(StateWriter& out) const {
  Motion::saveState(out);
  out.vector(guide_, putVec3);
  out.u64(guide_next_);
  out.vector(local_guide_, putVec3);
  local_.saveState(out);
}

void OptimisedMotion::loadState(StateReader& in) {
  Motion::loadState(in);
  in.vector(guide_, "optimised.guide", 24, getVec3);
  guide_next_ = static_cast<std::size_t>(in.u64("optimised.guide_next"));
  if (in.ok() && (guide_.empty() ? guide_next_ != 0 : guide_next_ >= guide_.size()))
    in.failAt("the next guide node is not on the guide", "optimised.guide_next");
  in.vector(local_guide_, "optimised.local_guide", 24, getVec3);
  local_.loadState(in);
}

}  // namespace omnitopo::planner
