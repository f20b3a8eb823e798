#pragma once
// Where a simulated frame's points come from: the ray-cast sensor (sim/sensor.h, Gaussian range noise per ray),
// or the stereo pipeline on rendered fisheye images (sim/camera_renderer.h -> perception/depth_pipeline.h), with
// the holes, smeared edges and wrong matches of real stereo. Either way the noise-free rays of the ray-cast
// sensor score coverage, so that the two sources are judged on the same cells (spec/sim.md SIM-6).

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/perception/depth_pipeline.h"
#include "omnitopo/perception/sgbm_matcher.h"
#include "omnitopo/sim/camera_renderer.h"
#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/ground_truth.h"
#include "omnitopo/sim/sensor.h"

namespace omnitopo::explore {

/// Which depth the planner flies on.
enum class DepthKind : std::uint8_t { Raycast, Stereo };

/// The pipeline's defaults for flying: every other pixel along u and v (OmniNxt's depth settings: pixel_step 2).
perception::DepthPipelineConfig defaultStereoPipeline();

/// The stereo source: a rig, its rendering and its pipeline.
struct StereoDepthConfig {
  /// Calibration file (a Kalibr camchain or an ITBT config); `omnitopo explore` defaults it to the data folder's
  /// OmniNxt camchain (fisheye/omninxt/fisheye_cams.yaml).
  std::string rig;
  double max_fov_deg = 190.0;  ///< full field of view of Kalibr cameras (OmniNxt's depth settings use 190)
  /// Render at this fraction of the calibrated resolution (whole pixels). 0.5: OmniNxt at 640 x 360, the
  /// resolution its 320 x 240 views sample (the full 1280 x 720 image is sampled at pyramid level 1).
  double render_scale = 0.5;
  sim::CameraRenderConfig render;
  perception::DepthPipelineConfig pipeline = defaultStereoPipeline();
  perception::SgbmConfig sgbm;  ///< num_disparities is the pipeline's (STEREO-7)
  /// OpenCV's thread count, fixed: StereoSGBM's 3-way mode splits the image into one stripe per thread, so the
  /// disparities depend on it; a fixed number keeps runs identical on every machine.
  int opencv_threads = 1;
  /// Names the bad field (render.noise_sigma, pipeline.confidence.min_range, ...).
  Status validate() const;
};

/// Where the planner's depth comes from.
struct DepthConfig {
  DepthKind source = DepthKind::Raycast;  ///< ray-cast (default) or stereo
  StereoDepthConfig stereo;               ///< used when source is Stereo
  /// Checks the stereo part (whichever source); the error names the field (stereo.render_scale, ...).
  Status validate() const;
};

/// What a stereo source did over a run.
struct DepthStats {
  std::size_t frames = 0;          ///< frames captured
  double render_s = 0.0;           ///< wall seconds spent rendering
  double pipeline_s = 0.0;         ///< wall seconds in the depth pipeline
  double points = 0.0;             ///< points over all frames
  perception::PixelCounts counts;  ///< where the pixels went, summed over frames and pairs
};

/// One frame's points for the planner at the vehicle's true pose (the simulator's side of the loop).
class DepthSource {
 public:
  virtual ~DepthSource() = default;
  /// One frame at the true body pose; the noise-free rays of the ray-cast sensor mark the tracker.
  virtual Frame capture(const sim::GroundTruth& gt, const Eigen::Isometry3d& T_W_B_true, double stamp_s,
                        sim::CoverageTracker* tracker) = 0;
  /// Zero for the ray-cast source.
  virtual DepthStats stats() const { return {}; }
  /// Frames captured so far: the sensor's frame index, which seeds the next frame's noise.
  virtual std::uint64_t frameIndex() const = 0;
  /// Continues at frame index i (a resumed run, CKPT-3).
  virtual void resumeAt(std::uint64_t i) = 0;
};

/// The source the config asks for; the stereo one reads its rig file and sets OpenCV's thread count.
/// Error: the rig file is missing or broken (the file, line and field named), or the pipeline cannot be built.
/// `sensor` is the ray-cast sensor's config (the stereo cloud is cut at its d_max too).
Result<std::unique_ptr<DepthSource>> makeDepthSource(const DepthConfig& cfg, const sim::SensorConfig& sensor);

/// Reads a calibration file: an ITBT config when it has a top-level `cameras` list, else a Kalibr camchain
/// (T_cam_imu extrinsics when every camera has them, with each camera's field of view capped at max_fov_deg).
Result<perception::Rig> loadRig(const std::string& path, double max_fov_deg);

}  // namespace omnitopo::explore
