#pragma once
// Pairs each cloud with the odometry at its stamp: the body pose is interpolated between the two odometry
// samples around the stamp (position linearly, attitude by slerp). A cloud whose stamp no sample is near enough
// is refused with the figure, never paired with a pose from another time.

#include <cstddef>
#include <deque>
#include <string>

#include <Eigen/Geometry>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"

namespace omnitopo::harness {

/// One odometry message: when, the pose of the body in the world, its velocity.
struct OdometrySample {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
  Vec3 v_W = Vec3::Zero();  ///< m/s, world frame
};

/// How far a cloud's stamp may be from the odometry it is paired with.
struct PairingConfig {
  double max_gap_s = 0.1;     ///< two samples around the stamp further apart than this are no basis to interpolate
  double tolerance_s = 0.02;  ///< a stamp outside the samples is paired with the nearest one this near, seconds
  double history_s = 2.0;     ///< samples older than this (behind the newest) are dropped, seconds
  /// Names the bad field.
  Status validate() const;
};

/// What pairing a stamp gave.
struct PoseAtStamp {
  enum class Kind {
    Paired,   ///< T_W_B holds the pose at the stamp
    Later,    ///< the stamp is after the newest sample (by less than the future limit): ask again on new odometry
    Refused,  ///< no pose is close enough in time; why says which figure
  };
  Kind kind = Kind::Refused;
  Eigen::Isometry3d T_W_B = Eigen::Isometry3d::Identity();
  std::string why;
};

/// A short history of odometry samples, stamps strictly increasing.
class OdometryBuffer {
 public:
  /// Precondition: cfg.validate() is ok.
  explicit OdometryBuffer(const PairingConfig& cfg);
  /// Adds a sample. Error (the sample is not kept) when it is not finite, its rotation is not orthonormal, or its
  /// stamp is not after the newest one (time jumped back).
  Status add(const OdometrySample& s);
  /// The pose at `stamp_s`: interpolated between the samples around it, or the nearest sample within tolerance_s
  /// when the stamp is before the oldest one or after the newest one; Later when it is after the newest one by
  /// more than tolerance_s but at most `future_limit_s`; else Refused.
  PoseAtStamp poseAt(double stamp_s, double future_limit_s) const;
  bool empty() const noexcept { return samples_.empty(); }
  /// Precondition: !empty().
  const OdometrySample& newest() const;
  std::size_t size() const noexcept { return samples_.size(); }
  /// Forgets every sample (a restart after time jumped back).
  void clear() noexcept { samples_.clear(); }

 private:
  PairingConfig cfg_;
  std::deque<OdometrySample> samples_;
};

/// The pose between a (at t = 0) and b (at t = 1) at fraction t in [0, 1]: position linear, rotation slerp.
Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t);

}  // namespace omnitopo::harness
