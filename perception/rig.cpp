#include "omnitopo/perception/rig.h"

#include <cmath>
#include <set>

namespace omnitopo::perception {

Status checkRig(const Rig& rig) {
  if (rig.cameras.empty()) return Error{"the rig has no camera", "cameras"};
  std::set<std::string> names;
  for (const Camera& c : rig.cameras) {
    if (!c.model) return Error{"no camera model", c.name};
    if (!names.insert(c.name).second) return Error{"camera name used twice", c.name};
    const Eigen::Matrix3d R = c.T_B_C.linear();
    if (!c.T_B_C.matrix().allFinite()) return Error{"pose is not finite", c.name};
    if (!(R.transpose() * R).isIdentity(1e-6) || std::abs(R.determinant() - 1.0) > 1e-6)
      return Error{"pose rotation is not a rotation (orthonormal, determinant 1)", c.name};
  }
  return Ok{};
}

}  // namespace omnitopo::perception
