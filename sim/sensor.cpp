#include "omnitopo/sim/sensor.h"

#include <cmath>

#include "omnitopo/sim/random.h"

namespace omnitopo::sim {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

bool divides(double whole, double step) {
  const double n = whole / step;
  return std::abs(n - std::round(n)) < 1e-9 * std::max(1.0, n);
}

bool fraction(double f) { return f >= 0.0 && f <= 1.0; }
}  // namespace

Status SensorConfig::validate() const {
  if (!(azimuth_step_deg > 0.0 && azimuth_step_deg <= 360.0) || !divides(360.0, azimuth_step_deg))
    return Error{"must be in (0, 360] and divide 360", "azimuth_step_deg"};
  if (!(elevation_min_deg >= -90.0 && elevation_min_deg <= 90.0))
    return Error{"must be in [-90, 90]", "elevation_min_deg"};
  if (!(elevation_max_deg >= elevation_min_deg && elevation_max_deg <= 90.0))
    return Error{"must be in [elevation_min_deg, 90]", "elevation_max_deg"};
  if (!(elevation_step_deg > 0.0) ||
      (elevation_max_deg > elevation_min_deg && !divides(elevation_max_deg - elevation_min_deg, elevation_step_deg)))
    return Error{"must be positive and divide the elevation band", "elevation_step_deg"};
  if (360.0 / azimuth_step_deg * ((elevation_max_deg - elevation_min_deg) / elevation_step_deg + 1.0) > 4.0e6)
    return Error{"more than 4 million rays per frame", "azimuth_step_deg"};
  if (!(d_max > 0.0) || !std::isfinite(d_max)) return Error{"must be a positive number of metres", "d_max"};
  if (!(d_min >= 0.0 && d_min < d_max)) return Error{"must be in [0, d_max)", "d_min"};
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) return Error{"must be positive", "rate_hz"};
  if (!(range_noise_k >= 0.0) || !std::isfinite(range_noise_k)) return Error{"must be >= 0", "range_noise_k"};
  if (!fraction(outlier_fraction)) return Error{"must be in [0, 1]", "outlier_fraction"};
  if (!fraction(dropout_fraction)) return Error{"must be in [0, 1]", "dropout_fraction"};
  if (!(odometry_sigma_m >= 0.0) || !std::isfinite(odometry_sigma_m)) return Error{"must be >= 0", "odometry_sigma_m"};
  if (!(odometry_sigma_yaw_deg >= 0.0) || !std::isfinite(odometry_sigma_yaw_deg))
    return Error{"must be >= 0", "odometry_sigma_yaw_deg"};
  return Ok{};
}

std::vector<Vec3> rayDirections(const SensorConfig& cfg) {
  const int n_az = static_cast<int>(std::lround(360.0 / cfg.azimuth_step_deg));
  const int n_el =
      static_cast<int>(std::lround((cfg.elevation_max_deg - cfg.elevation_min_deg) / cfg.elevation_step_deg)) + 1;
  std::vector<Vec3> dirs;
  dirs.reserve(static_cast<std::size_t>(n_az) * static_cast<std::size_t>(n_el));
  for (int a = 0; a < n_az; ++a) {
    const double az = a * cfg.azimuth_step_deg * kDeg;
    for (int e = 0; e < n_el; ++e) {
      const double el = (cfg.elevation_min_deg + e * cfg.elevation_step_deg) * kDeg;
      dirs.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
  }
  return dirs;
}

DepthSensor::DepthSensor(const SensorConfig& cfg) : cfg_(cfg) {
  OMNITOPO_EXPECTS("SIM-5", cfg.validate().ok());
  dirs_B_ = rayDirections(cfg_);
}

Frame DepthSensor::capture(const GroundTruth& gt, const Eigen::Isometry3d& T_W_B_true, double stamp_s,
                           CoverageTracker* tracker) {
  OMNITOPO_EXPECTS("SIM-5", T_W_B_true.matrix().allFinite());
  std::mt19937_64 rng = seededRng(cfg_.seed, frame_index_++);
  Frame frame;
  frame.stamp_s = stamp_s;
  frame.T_W_B = T_W_B_true;
  frame.points_B.reserve(dirs_B_.size());
  const Vec3 origin = T_W_B_true.translation();
  const Eigen::Matrix3d R = T_W_B_true.linear();
  for (const Vec3& d_B : dirs_B_) {
    const Vec3 d_W = (R * d_B).normalized();
    const RayHit hit =
        tracker ? gt.traverse(origin, d_W, cfg_.d_max, [tracker](std::size_t i) { tracker->markObserved(i); })
                : gt.castRay(origin, d_W, cfg_.d_max);
    double range = hit.hit ? hit.range : -1.0;
    if (cfg_.noise) {
      // Four draws per ray whatever happens, so one ray's outcome never shifts the next ray's noise.
      const double u_drop = uniform01(rng);
      const double u_out = uniform01(rng);
      const double u_range = uniform01(rng);
      const double g = standardNormal(rng);
      if (u_drop < cfg_.dropout_fraction) {
        range = -1.0;
      } else if (u_out < cfg_.outlier_fraction) {
        range = cfg_.d_min + (cfg_.d_max - cfg_.d_min) * u_range;
      } else if (range >= 0.0) {
        range += cfg_.range_noise_k * range * range * g;
      }
    }
    if (range < cfg_.d_min || range > cfg_.d_max) continue;  // no return, cut off near the rig, or beyond d_max
    frame.points_B.push_back((d_B * range).cast<float>());
  }
  if (cfg_.odometry_noise) {
    Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
    delta.translation() = Vec3(standardNormal(rng), standardNormal(rng), standardNormal(rng)) * cfg_.odometry_sigma_m;
    delta.linear() =
        Eigen::AngleAxisd(standardNormal(rng) * cfg_.odometry_sigma_yaw_deg * kDeg, Vec3::UnitZ()).toRotationMatrix();
    frame.T_W_B = delta * T_W_B_true;
  }
  for (const Point3f& p : frame.points_B) OMNITOPO_ENSURES("SIM-5", p.norm() <= cfg_.d_max * (1.0 + 1e-6) + 1e-6);
  return frame;
}

}  // namespace omnitopo::sim
