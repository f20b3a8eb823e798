#include "omnitopo/planner/explorer_config.h"

#include <cmath>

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

Status ExplorerConfig::validate(const VehicleLimits& limits) const {
  if (Status s = limits.validate(); !s) return s;
  if (Status s = graph.validate(); !s) return s;
  if (Status s = global.validate(); !s) return s;
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(reach_radius)) return Error{"must be finite and positive", "explorer.reach_radius"};
  if (!(std::isfinite(correction_range) && correction_range >= 0.0))
    return Error{"must be finite and ≥ 0", "explorer.correction_range"};
  if (correction_confirmations < 1) return Error{"must be at least 1", "explorer.correction_confirmations"};
  if (blocked_confirmations < 0) return Error{"must be ≥ 0 (0: no check)", "explorer.blocked_confirmations"};
  if (!(std::isfinite(blocked_lookahead) && blocked_lookahead >= 0.0))
    return Error{"must be finite and ≥ 0", "explorer.blocked_lookahead"};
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
      !(graph.visibility.rule == SightRule::Corridor && graph.visibility.corridor_half_width > limits.radius))
    return Error{"needs the Corridor sight rule with graph.visibility.corridor_half_width above the vehicle's radius",
                 "explorer.fly_through_nodes"};
  if (local_motion == LocalMotion::Optimised) return local.validate(limits);
  return Ok{};
}

}  // namespace omnitopo::planner
