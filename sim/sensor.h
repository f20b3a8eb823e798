#pragma once
// The omnidirectional depth sensor: the four-fisheye rig's coverage as a grid of rays (full azimuth, an
// elevation band), ray cast against the ground truth, with a stereo-like noise model. Output in the body frame.

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/ground_truth.h"

namespace omnitopo::sim {

/// Sensor geometry, rate and noise. Defaults: 180 x 61 = 10,980 rays per frame, 10 Hz, noise on.
struct SensorConfig {
  double azimuth_step_deg = 2.0;        ///< angular step in azimuth over the full 360 deg; must divide 360
  double elevation_min_deg = -60.0;     ///< lowest ray elevation (body frame, 0 = horizontal)
  double elevation_max_deg = 60.0;      ///< highest ray elevation
  double elevation_step_deg = 2.0;      ///< angular step in elevation; must divide the band
  double d_max = 5.0;                   ///< metres: nothing beyond it is reported
  double d_min = 0.1;                   ///< metres: range cut-off near the rig; closer returns are dropped
  double rate_hz = 10.0;                ///< frames per second the simulation loop captures (2 Hz on the real drone)
  bool noise = true;                    ///< false: exact ranges, no outliers, no dropouts
  double range_noise_k = 0.011;         ///< 1/m: range sigma = k r^2 (0.011 gives 0.099 m at 3 m, 0.275 m at 5 m)
  double outlier_fraction = 0.005;      ///< fraction of rays that return a uniformly random range in [d_min, d_max]
  double dropout_fraction = 0.02;       ///< fraction of rays that return nothing
  std::uint64_t seed = 1;               ///< noise seed: frame i uses std::mt19937_64 seeded with (seed, i)
  bool odometry_noise = false;          ///< perturb the reported T_W_B (the rays always use the true pose)
  double odometry_sigma_m = 0.02;       ///< metres per axis, when odometry_noise
  double odometry_sigma_yaw_deg = 0.5;  ///< degrees about z, when odometry_noise
  /// Names the bad field.
  Status validate() const;
  /// 1 / rate_hz, seconds.
  double periodS() const { return 1.0 / rate_hz; }
};

/// The unit ray directions in the body frame, azimuth-major (azimuth 0 = +x, counter-clockwise about +z).
std::vector<Vec3> rayDirections(const SensorConfig& cfg);

/// A seeded sensor; frame i's noise depends only on (seed, i), so the same seed gives the same frames.
class DepthSensor {
 public:
  /// Precondition: cfg.validate() is ok.
  explicit DepthSensor(const SensorConfig& cfg);
  /// The configuration it was built with.
  const SensorConfig& config() const noexcept { return cfg_; }
  /// The ray directions, body frame, unit: rayDirections(config()).
  const std::vector<Vec3>& directionsB() const noexcept { return dirs_B_; }
  /// Number of frames captured so far (the index of the next frame).
  std::uint64_t frameIndex() const noexcept { return frame_index_; }
  /// Continues at frame index i (a resumed run, CKPT-3): the next capture draws frame i's noise.
  void resumeAt(std::uint64_t i) noexcept { frame_index_ = i; }

  /// One frame at the true body pose: points in the body frame, T_W_B = the true pose (perturbed when
  /// odometry_noise). When tracker is given, the noise-free rays mark what they pass through.
  Frame capture(const GroundTruth& gt, const Eigen::Isometry3d& T_W_B_true, double stamp_s,
                CoverageTracker* tracker = nullptr);

  /// Bytes held (capacity).
  std::size_t memoryBytes() const noexcept { return dirs_B_.capacity() * sizeof(Vec3); }

 private:
  SensorConfig cfg_;
  std::vector<Vec3> dirs_B_;
  std::uint64_t frame_index_ = 0;
};

}  // namespace omnitopo::sim
