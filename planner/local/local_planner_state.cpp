// The local planner's checkpoint state (spec/checkpoint.md CKPT-3): the kept plan decides whether the next call
// keeps flying it, so a resumed run must hold it exactly. The grid is rebuilt from every frame before use and its
// buffers have a fixed size (their capacity comes from the config), so it is not written.
#include "omnitopo/planner/local/local_planner.h"

namespace omnitopo::planner {

void LocalPlanner::saveState(StateWriter& out) const {
  out.flag(kept_.has_value());
  if (kept_) kept_->saveState(out);
  out.vec3(kept_goal_);
  out.f64(kept_until_);
  out.flag(kept_rest_);
}

void LocalPlanner::loadState(StateReader& in) {
  kept_.reset();
  if (in.flag("local.kept")) {
    Trajectory t;
    t.loadState(in);
    if (in.ok()) kept_ = std::move(t);
  }
  kept_goal_ = in.finiteVec3("local.kept_goal");
  kept_until_ = in.finite("local.kept_until");
  kept_rest_ = in.flag("local.kept_rest");
  if (!in.ok()) kept_.reset();
}

}  // namespace omnitopo::planner
