#pragma once
// The simulator's cameras: fisheye images of the ground truth for a camera rig, each pixel's ray cast through
// the voxel grid (spec/render.md RENDER-*). sim/ uses perception/'s camera models and rigs for this; perception/
// knows nothing of the simulator. Every voxel face plane is a surface with its own seeded procedural texture,
// and square patches of it carry none, on purpose (stereo finds nothing there); the cameras differ in gain and
// offset, and every image gets seeded noise. Each pixel's true range comes with it.

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "omnitopo/core/result.h"
#include "omnitopo/perception/rig.h"
#include "omnitopo/sim/ground_truth.h"

namespace omnitopo::sim {

/// How the cameras render.
struct CameraRenderConfig {
  double max_range = 10.0;            ///< metres: a ray that hits nothing closer sees the flat far grey
  double textureless_fraction = 0.1;  ///< probability that a patch of a surface has no texture
  double patch_size = 1.0;            ///< metres: edge of the square patches a surface is split into
  double exposure_spread = 0.25;      ///< camera gains are drawn in [1 - s, 1 + s]
  double offset_spread = 12.0;        ///< camera offsets are drawn in [-s, s] grey levels
  double noise_sigma = 2.0;           ///< per-pixel Gaussian noise, grey levels
  std::uint64_t seed = 1;             ///< textures, exposures and noise
  /// Names the bad field.
  Status validate() const;
};

/// A camera's exposure: grey = gain x albedo + offset (+ noise).
struct Exposure {
  double gain = 1.0;    ///< multiplies the albedo
  double offset = 0.0;  ///< grey levels added after the gain
};

/// A point on a surface of the voxel world: the face plane (normal axis, which side faces the viewer, the
/// plane's index on the grid) and the point's two in-plane world coordinates, metres.
struct SurfacePoint {
  int axis = 0;            ///< 0, 1, 2: the face's normal is along x, y or z
  int side = 1;            ///< +1: the face looks towards +axis, -1 towards -axis
  std::int64_t plane = 0;  ///< index of the grid plane the face lies in
  ///@{
  double s = 0.0, t = 0.0;  ///< world coordinates along axis + 1 and axis + 2 (mod 3), metres
  ///@}
};

/// One rendered frame, per camera (in the rig's order): an 8-bit grey image (CV_8U) and the true range per
/// pixel (CV_32F, metres along the pixel's ray from the camera centre to where it enters the first occupied
/// cube; 0 where the ray hit nothing within max_range or the pixel has no ray), both of the model's size.
struct RenderedFrame {
  std::vector<cv::Mat> images;   ///< per camera: CV_8U grey
  std::vector<cv::Mat> range_m;  ///< per camera: CV_32F true range, metres (0: no hit or no ray)
};

/// Renders a rig's cameras in a ground truth: built once per rig (every pixel's ray), then render() per frame.
class CameraRenderer {
 public:
  /// Precomputes every pixel's ray. Error: the config is invalid or the rig is not (checkRig).
  static Result<CameraRenderer> create(const perception::Rig& rig, const CameraRenderConfig& cfg);

  /// The rig it renders.
  const perception::Rig& rig() const noexcept { return rig_; }
  /// The configuration it was created with.
  const CameraRenderConfig& config() const noexcept { return cfg_; }
  /// Per camera, drawn from the seed.
  const std::vector<Exposure>& exposures() const noexcept { return exposure_; }

  /// Renders every camera at body pose T_W_B; frame_index seeds the noise (RENDER-1, RENDER-2).
  RenderedFrame render(const GroundTruth& gt, const Eigen::Isometry3d& T_W_B, std::uint64_t frame_index) const;

  /// The surface point where a ray from `origin` along unit `dir` entered occupied cube `cell` after `range`
  /// metres: the face whose plane the entry point lies on.
  static SurfacePoint surfaceAt(const GroundTruth& gt, const Vec3& origin, const Vec3& dir, double range,
                                std::size_t cell);
  /// The patch of the surface at q carries no texture (RENDER-3).
  bool textureless(const SurfacePoint& q) const;
  /// The surface grey level (before exposure and noise) at q seen with a pixel footprint of `footprint_m`
  /// metres: finer texture than two footprints is faded out so that one sample per pixel does not alias.
  double albedo(const SurfacePoint& q, double footprint_m) const;

 private:
  CameraRenderer() = default;

  perception::Rig rig_;
  CameraRenderConfig cfg_;
  std::vector<std::vector<Eigen::Vector3f>> rays_B_;  ///< per camera, per pixel: unit ray in the body frame, or 0
  std::vector<std::vector<float>> pixel_angle_;       ///< per camera, per pixel: radians to the next pixel's ray
  std::vector<Exposure> exposure_;
};

}  // namespace omnitopo::sim
