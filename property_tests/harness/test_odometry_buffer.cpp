// Pairing clouds with odometry (spec/harness.md HARN-1).

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "omnitopo/harness/odometry_buffer.h"

using namespace omnitopo;
using namespace omnitopo::harness;

namespace {
OdometrySample sample(double t, const Vec3& p, double yaw) {
  OdometrySample s;
  s.stamp_s = t;
  s.T_W_B = Eigen::Isometry3d::Identity();
  s.T_W_B.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  s.T_W_B.translation() = p;
  return s;
}
}  // namespace

// spec: HARN-1
RC_GTEST_PROP(OdometryBuffer, interpolatesBetweenTheSamplesAroundTheStamp, ()) {
  PairingConfig cfg;
  cfg.history_s = 3.0;  // keeps every sample below (up to 28 x 0.09 s): this property is about interpolation
  OdometryBuffer buf(cfg);
  const int n = *rc::gen::inRange(2, 30);
  const double dt = 0.01 * *rc::gen::inRange(1, 10);  // within max_gap
  // A motion at constant velocity and yaw rate: interpolation is exact on it.
  const Vec3 v(*rc::gen::inRange(-20, 20) * 0.1, *rc::gen::inRange(-20, 20) * 0.1, 0.0);
  const double w = *rc::gen::inRange(-10, 10) * 0.1;
  for (int i = 0; i < n; ++i) RC_ASSERT(buf.add(sample(i * dt, i * dt * v, i * dt * w)).ok());
  const double s = (n - 1) * dt * *rc::gen::inRange(0, 1000) / 1000.0;
  const PoseAtStamp p = buf.poseAt(s, 0.5);
  RC_ASSERT(p.kind == PoseAtStamp::Kind::Paired);
  RC_ASSERT((p.T_W_B.translation() - s * v).norm() < 1e-9);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(s * w, Vec3::UnitZ()).toRotationMatrix();
  RC_ASSERT((p.T_W_B.linear() - R).norm() < 1e-9);
}

// spec: HARN-1
TEST(OdometryBuffer, refusesBeyondTheToleranceAndAcrossAGap) {
  PairingConfig cfg;  // max_gap 0.1, tolerance 0.02
  OdometryBuffer buf(cfg);
  ASSERT_TRUE(buf.add(sample(1.0, Vec3(0, 0, 1), 0)).ok());
  ASSERT_TRUE(buf.add(sample(1.05, Vec3(0.1, 0, 1), 0)).ok());
  ASSERT_TRUE(buf.add(sample(1.30, Vec3(0.6, 0, 1), 0)).ok());  // a 0.25 s gap
  EXPECT_EQ(buf.poseAt(1.025, 0.5).kind, PoseAtStamp::Kind::Paired);
  const PoseAtStamp gap = buf.poseAt(1.2, 0.5);
  EXPECT_EQ(gap.kind, PoseAtStamp::Kind::Refused);
  EXPECT_NE(gap.why.find("gap of 0.250 s"), std::string::npos) << gap.why;
  EXPECT_EQ(buf.poseAt(0.99, 0.5).kind, PoseAtStamp::Kind::Paired);  // 0.01 s before, within tolerance
  const PoseAtStamp old = buf.poseAt(0.9, 0.5);
  EXPECT_EQ(old.kind, PoseAtStamp::Kind::Refused);
  EXPECT_NE(old.why.find("0.100 s before"), std::string::npos) << old.why;
  EXPECT_EQ(buf.poseAt(1.31, 0.5).kind, PoseAtStamp::Kind::Paired);
  EXPECT_EQ(buf.poseAt(1.5, 0.5).kind, PoseAtStamp::Kind::Later);
  const PoseAtStamp future = buf.poseAt(3.0, 0.5);
  EXPECT_EQ(future.kind, PoseAtStamp::Kind::Refused);
  EXPECT_NE(future.why.find("1.700 s after"), std::string::npos) << future.why;
}

// spec: HARN-1
TEST(OdometryBuffer, refusesBadSamplesAndTimeGoingBack) {
  OdometryBuffer buf(PairingConfig{});
  ASSERT_TRUE(buf.add(sample(1.0, Vec3(0, 0, 1), 0)).ok());
  auto nan = sample(1.1, Vec3(NAN, 0, 1), 0);
  EXPECT_FALSE(buf.add(nan).ok());
  auto skew = sample(1.1, Vec3(0, 0, 1), 0);
  skew.T_W_B.linear() *= 1.5;  // not a rotation (a quaternion far from unit length)
  EXPECT_FALSE(buf.add(skew).ok());
  const Status back = buf.add(sample(0.5, Vec3(0, 0, 1), 0));
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error().message.find("went back by 0.500 s"), std::string::npos) << back.error().message;
  EXPECT_EQ(buf.size(), 1U);
}
