#pragma once
// What the trajectory optimisers ask of a map: the clearance at a position and its gradient (OMPL style: one
// pure virtual, the map stays on the caller's side).

#include "omnitopo/core/frame.h"

namespace omnitopo::trajopt {

/// Clearance to the nearest obstacle, metres, with its gradient (world frame).
class ClearanceField {
 public:
  virtual ~ClearanceField() = default;
  /// Clearance at p_W, metres (may be negative where the map forbids p_W); grad_W (if not null): ∂clearance/∂p.
  virtual double clearance(const Vec3& p_W, Vec3* grad_W) const = 0;
};

}  // namespace omnitopo::trajopt
