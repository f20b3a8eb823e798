#include "omnitopo/perception/scaled_model.h"

#include <cmath>

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

Result<CameraModelPtr> ScaledModel::make(CameraModelPtr inner, double scale) {
  if (!inner) return Error{"no camera model to scale", "model"};
  if (!(scale > 0.0 && scale <= 4.0)) return Error{"must be in (0, 4]", "scale"};
  const ImageSize s = inner->imageSize();
  const double w = s.width * scale, h = s.height * scale;
  if (w != std::round(w) || h != std::round(h) || w < 1.0 || h < 1.0)
    return Error{"scales " + std::to_string(s.width) + " x " + std::to_string(s.height) + " to a fraction of a pixel",
                 "scale"};
  const ImageSize size{static_cast<int>(w), static_cast<int>(h)};
  return CameraModelPtr(new ScaledModel(std::move(inner), scale, size));
}

bool ScaledModel::projectImpl(const Vec3& p_C, Vec2& uv, ProjectionJacobian* J) const {
  const std::optional<Vec2> at = J ? inner_->project(p_C, *J) : inner_->project(p_C);
  if (!at) return false;
  uv = (*at + Vec2(0.5, 0.5)) * scale_ - Vec2(0.5, 0.5);
  if (J) *J *= scale_;
  OMNITOPO_ENSURES("CAM-5", uv.allFinite());
  return true;
}

bool ScaledModel::unprojectImpl(const Vec2& uv, Vec3& ray_C) const {
  const std::optional<Vec3> ray = inner_->unproject((uv + Vec2(0.5, 0.5)) / scale_ - Vec2(0.5, 0.5));
  if (!ray) return false;
  ray_C = *ray;
  return true;
}

Result<Rig> scaledRig(const Rig& rig, double scale) {
  Rig out = rig;
  for (Camera& c : out.cameras) {
    Result<CameraModelPtr> m = ScaledModel::make(c.model, scale);
    if (!m) return Error{m.error().message, c.name + "." + m.error().where};
    c.model = std::move(m.value());
  }
  return out;
}

}  // namespace omnitopo::perception
