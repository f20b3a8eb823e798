#include "omnitopo/harness/odometry_buffer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace omnitopo::harness {

namespace {
std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", s);
  return buf;
}
}  // namespace

Status PairingConfig::validate() const {
  if (!(max_gap_s > 0.0 && std::isfinite(max_gap_s))) return Error{"must be a positive number of seconds", "max_gap_s"};
  if (!(tolerance_s >= 0.0 && std::isfinite(tolerance_s)))
    return Error{"must be a non-negative number of seconds", "tolerance_s"};
  if (!(history_s >= max_gap_s && std::isfinite(history_s)))
    return Error{"must be at least max_gap_s (" + seconds(max_gap_s) + ")", "history_s"};
  return Ok{};
}

OdometryBuffer::OdometryBuffer(const PairingConfig& cfg) : cfg_(cfg) {
  OMNITOPO_EXPECTS("HARN-1", cfg.validate().ok());
}

const OdometrySample& OdometryBuffer::newest() const {
  OMNITOPO_EXPECTS("HARN-1", !samples_.empty());
  return samples_.back();
}

Status OdometryBuffer::add(const OdometrySample& s) {
  if (!std::isfinite(s.stamp_s)) return Error{"stamp is not finite", "odometry.stamp"};
  if (!s.T_W_B.matrix().allFinite()) return Error{"pose is not finite", "odometry.pose"};
  if (!s.v_W.allFinite()) return Error{"velocity is not finite", "odometry.twist"};
  const Eigen::Matrix3d R = s.T_W_B.linear();
  if (!(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-6))
    return Error{"orientation is not a unit quaternion", "odometry.pose.orientation"};
  if (!samples_.empty() && s.stamp_s <= samples_.back().stamp_s)
    return Error{"stamp went back by " + seconds(samples_.back().stamp_s - s.stamp_s) + " (time jumped back)",
                 "odometry.stamp"};
  samples_.push_back(s);
  while (samples_.size() > 2 && samples_.back().stamp_s - samples_.front().stamp_s > cfg_.history_s)
    samples_.pop_front();
  return Ok{};
}

Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = qa.slerp(t, qb).normalized().toRotationMatrix();
  out.translation() = (1.0 - t) * a.translation() + t * b.translation();
  return out;
}

PoseAtStamp OdometryBuffer::poseAt(double stamp_s, double future_limit_s) const {
  PoseAtStamp out;
  if (!std::isfinite(stamp_s)) {
    out.why = "cloud stamp is not finite";
    return out;
  }
  if (samples_.empty()) {
    out.kind = PoseAtStamp::Kind::Later;
    return out;
  }
  const OdometrySample& first = samples_.front();
  const OdometrySample& last = samples_.back();
  if (stamp_s > last.stamp_s) {
    const double ahead = stamp_s - last.stamp_s;
    if (ahead <= cfg_.tolerance_s) {
      out.kind = PoseAtStamp::Kind::Paired;
      out.T_W_B = last.T_W_B;
    } else if (ahead <= future_limit_s) {
      out.kind = PoseAtStamp::Kind::Later;
    } else {
      out.why = "cloud stamp is " + seconds(ahead) + " after the newest odometry (limit " + seconds(future_limit_s) +
                "): are the clocks of the two sources the same?";
    }
    return out;
  }
  if (stamp_s < first.stamp_s) {
    const double behind = first.stamp_s - stamp_s;
    if (behind <= cfg_.tolerance_s) {
      out.kind = PoseAtStamp::Kind::Paired;
      out.T_W_B = first.T_W_B;
    } else {
      out.why = "cloud stamp is " + seconds(behind) + " before the oldest odometry kept (tolerance " +
                seconds(cfg_.tolerance_s) + ")";
    }
    return out;
  }
  // first <= stamp <= last: the first sample at or after the stamp, and the one before it.
  const auto after = std::lower_bound(samples_.begin(), samples_.end(), stamp_s,
                                      [](const OdometrySample& s, double t) { return s.stamp_s < t; });
  if (after->stamp_s == stamp_s) {
    out.kind = PoseAtStamp::Kind::Paired;
    out.T_W_B = after->T_W_B;
    return out;
  }
  const OdometrySample& b = *after;
  const OdometrySample& a = *(after - 1);
  const double gap = b.stamp_s - a.stamp_s;
  if (gap > cfg_.max_gap_s) {
    out.why = "the odometry around the cloud stamp has a gap of " + seconds(gap) + " (max_gap " +
              seconds(cfg_.max_gap_s) + ")";
    return out;
  }
  out.kind = PoseAtStamp::Kind::Paired;
  out.T_W_B = interpolatePose(a.T_W_B, b.T_W_B, (stamp_s - a.stamp_s) / gap);
  OMNITOPO_ENSURES("HARN-1", a.stamp_s < stamp_s && stamp_s < b.stamp_s && out.T_W_B.matrix().allFinite());
  return out;
}

}  // namespace omnitopo::harness
