#pragma once
// A camera model at another image resolution: the same lens imaged onto a sensor scaled by s (a resized image).
// Pixel centres follow the convention of camera_model.h: (u_s, v_s) = ((u, v) + 0.5) s - 0.5 (spec CAM-5).

#include "omnitopo/core/result.h"
#include "omnitopo/perception/camera_model.h"
#include "omnitopo/perception/rig.h"

namespace omnitopo::perception {

/// A camera model on an image `scale` times the size of the inner model's (spec CAM-5).
class ScaledModel final : public CameraModel {
 public:
  /// `inner` at `scale` (0 < scale <= 4): the scaled size, width x scale by height x scale, must be whole pixels.
  static Result<CameraModelPtr> make(CameraModelPtr inner, double scale);
  /// The inner model's kind (a resized image of the same lens).
  std::string_view kind() const override { return inner_->kind(); }
  /// The scaled image size.
  ImageSize imageSize() const override { return size_; }
  /// The inner model's largest angle from the optical axis, radians.
  double maxAngle() const override { return inner_->maxAngle(); }
  /// The model it scales.
  const CameraModel& inner() const noexcept { return *inner_; }
  /// Scaled pixels per inner pixel.
  double scale() const noexcept { return scale_; }

 protected:
  bool projectImpl(const Vec3& p_C, Vec2& uv, ProjectionJacobian* J) const override;
  bool unprojectImpl(const Vec2& uv, Vec3& ray_C) const override;

 private:
  ScaledModel(CameraModelPtr inner, double scale, ImageSize size)
      : inner_(std::move(inner)), scale_(scale), size_(size) {}
  CameraModelPtr inner_;
  double scale_ = 1.0;
  ImageSize size_;
};

/// Every camera of the rig at `scale` (poses unchanged); the error names the camera.
Result<Rig> scaledRig(const Rig& rig, double scale);

}  // namespace omnitopo::perception
