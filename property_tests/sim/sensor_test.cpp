// Tests of sim/sensor.h: range limits, points on surfaces, body frame, determinism, noise level.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/sim/sensor.h"
#include "property_tests/sim/test_util.h"

namespace omnitopo::sim {
namespace {

Eigen::Isometry3d randomPose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() =
      Vec3(*rc::gen::inRange(50, 551) * 0.01, *rc::gen::inRange(50, 551) * 0.01, *rc::gen::inRange(50, 251) * 0.01);
  const double yaw = *rc::gen::inRange(0, 360);
  const double roll = *rc::gen::inRange(-30, 31);
  T.linear() =
      (Eigen::AngleAxisd(yaw * M_PI / 180, Vec3::UnitZ()) * Eigen::AngleAxisd(roll * M_PI / 180, Vec3::UnitX()))
          .toRotationMatrix();
  return T;
}

SensorConfig noiseFree() {
  SensorConfig cfg;
  cfg.noise = false;
  return cfg;
}

// spec: SIM-5
TEST(SimSensor, defaultsAreTheDocumentedOnes) {
  const SensorConfig cfg;
  EXPECT_TRUE(cfg.validate().ok());
  EXPECT_EQ(rayDirections(cfg).size(), 180u * 61u);
  EXPECT_EQ(cfg.d_max, 5.0);
  EXPECT_EQ(cfg.rate_hz, 10.0);
  EXPECT_TRUE(cfg.noise);
  EXPECT_NEAR(cfg.range_noise_k * 9.0, 0.1, 0.002);  // sigma 0.1 m at 3 m
  SensorConfig bad;
  bad.azimuth_step_deg = 7.0;
  EXPECT_EQ(bad.validate().error().where, "azimuth_step_deg");
  bad = SensorConfig{};
  bad.dropout_fraction = 1.5;
  EXPECT_EQ(bad.validate().error().where, "dropout_fraction");
  bad = SensorConfig{};
  bad.d_min = 6.0;
  EXPECT_EQ(bad.validate().error().where, "d_min");
}

// spec: SIM-5
RC_GTEST_PROP(SimSensor, noPointBeyondDmaxOrInsideTheCutOff, ()) {
  SensorConfig cfg;
  cfg.d_max = *rc::gen::inRange(5, 60) * 0.1;
  cfg.seed = *rc::gen::arbitrary<std::uint64_t>();
  cfg.outlier_fraction = 0.05;
  DepthSensor sensor(cfg);
  const Frame f = sensor.capture(test::furnishedRoom(), randomPose(), 0.0);
  RC_ASSERT(!f.points_B.empty());
  for (const Point3f& p : f.points_B) {
    RC_ASSERT(p.norm() <= cfg.d_max + 1e-5);
    RC_ASSERT(p.norm() >= cfg.d_min - 1e-5);
  }
}

// The sensor's ray that returned p_B: its azimuth and elevation snapped to the grid (the float point is off its
// ray by ~1e-7 rad, the grid step is 2 deg). The ray is taken from the grid, never rebuilt from the point: a
// direction rebuilt from a float point and cast at a grazing surface hits up to millimetres before it.
Vec3 rayOf(const Point3f& p_B, const SensorConfig& cfg, const std::vector<Vec3>& dirs) {
  const int n_az = static_cast<int>(std::lround(360.0 / cfg.azimuth_step_deg));
  const int n_el =
      static_cast<int>(std::lround((cfg.elevation_max_deg - cfg.elevation_min_deg) / cfg.elevation_step_deg)) + 1;
  const Vec3 p = p_B.cast<double>();
  const double az_deg = std::atan2(p.y(), p.x()) * 180.0 / M_PI;
  const double el_deg = std::asin(std::clamp(p.z() / p.norm(), -1.0, 1.0)) * 180.0 / M_PI;
  const int a = static_cast<int>((std::lround(az_deg / cfg.azimuth_step_deg) % n_az + n_az) % n_az);
  const int e = static_cast<int>(std::lround((el_deg - cfg.elevation_min_deg) / cfg.elevation_step_deg));
  RC_ASSERT(e >= 0);
  RC_ASSERT(e < n_el);
  const Vec3 d_B = dirs[static_cast<std::size_t>(a) * static_cast<std::size_t>(n_el) + static_cast<std::size_t>(e)];
  RC_ASSERT(d_B.dot(p.normalized()) > 1.0 - 1e-9);
  return d_B;
}

// spec: SIM-5
RC_GTEST_PROP(SimSensor, noiseFreePointsLieOnOccupiedCells, ()) {
  const Eigen::Isometry3d T = randomPose();
  if (!test::furnishedRoom().isSphereFree(T.translation(), 0.0)) RC_DISCARD("pose inside an obstacle");
  DepthSensor sensor(noiseFree());
  const Frame f = sensor.capture(test::furnishedRoom(), T, 0.0);
  RC_ASSERT(f.T_W_B.isApprox(T));
  const std::vector<Vec3> dirs = rayDirections(sensor.config());
  for (const Point3f& p_B : f.points_B) {
    const Vec3 p_W = T * p_B.cast<double>();
    // The point is where its ray enters an occupied cell: on the surface of an occupied cube (to float
    // precision), and the ray's first hit is at the point's range (to float precision).
    RC_ASSERT(!test::furnishedRoom().isSphereFree(p_W, 1e-4));
    const Vec3 d_W = (T.linear() * rayOf(p_B, sensor.config(), dirs)).normalized();
    const RayHit hit = test::furnishedRoom().castRay(T.translation(), d_W, sensor.config().d_max);
    RC_ASSERT(hit.hit);
    const double range = p_B.cast<double>().norm();
    RC_ASSERT(std::abs(hit.range - range) <= 1e-6 * std::max(1.0, range));
  }
}

// spec: SIM-5
TEST(SimSensor, pointsAreInTheBodyFrame) {
  // Yaw by a multiple of the azimuth step maps the ray set onto itself: the same world points come back,
  // and in the body frame they are rotated the other way.
  Eigen::Isometry3d T0 = Eigen::Isometry3d::Identity();
  T0.translation() = Vec3(3.0, 3.0, 1.5);
  Eigen::Isometry3d T1 = T0;
  T1.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  DepthSensor s0(noiseFree()), s1(noiseFree());
  const Frame f0 = s0.capture(test::furnishedRoom(), T0, 0.0);
  const Frame f1 = s1.capture(test::furnishedRoom(), T1, 0.0);
  ASSERT_EQ(f0.points_B.size(), f1.points_B.size());
  // Ray (azimuth a, elevation e) of the yawed body sees what ray (a + 90 deg, e) of the unrotated body sees.
  const std::size_t n_el = 61, shift = 45 * n_el;
  std::size_t close = 0;
  for (std::size_t i = 0; i < f1.points_B.size(); ++i) {
    const Vec3 w1 = T1 * f1.points_B[i].cast<double>();
    const Vec3 w0 = T0 * f0.points_B[(i + shift) % f0.points_B.size()].cast<double>();
    close += (w1 - w0).norm() < 1e-3;
  }
  EXPECT_GT(close, f1.points_B.size() * 99 / 100);
  // Rotating the body back: R^T (p_W - t) equals the reported point.
  const Vec3 p_W = T1 * f1.points_B[0].cast<double>();
  EXPECT_TRUE((T1.inverse() * p_W).isApprox(f1.points_B[0].cast<double>(), 1e-6));
}

// spec: SIM-5
TEST(SimSensor, sameSeedSameFramesBitForBit) {
  SensorConfig cfg;
  cfg.odometry_noise = true;
  cfg.seed = 42;
  DepthSensor a(cfg), b(cfg);
  cfg.seed = 43;
  DepthSensor c(cfg);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  bool differs = false;
  for (int i = 0; i < 5; ++i) {
    T.translation() = Vec3(2.0 + 0.3 * i, 3.0, 1.5);
    const Frame fa = a.capture(test::furnishedRoom(), T, 0.1 * i);
    const Frame fb = b.capture(test::furnishedRoom(), T, 0.1 * i);
    const Frame fc = c.capture(test::furnishedRoom(), T, 0.1 * i);
    ASSERT_EQ(fa.points_B.size(), fb.points_B.size());
    EXPECT_EQ(0, std::memcmp(fa.points_B.data(), fb.points_B.data(), fa.points_B.size() * sizeof(Point3f)));
    EXPECT_TRUE(fa.T_W_B.matrix() == fb.T_W_B.matrix());
    differs = differs || fa.points_B.size() != fc.points_B.size() ||
              std::memcmp(fa.points_B.data(), fc.points_B.data(), fa.points_B.size() * sizeof(Point3f)) != 0;
    EXPECT_FALSE(fa.T_W_B.isApprox(T, 1e-9));  // odometry noise is on
  }
  EXPECT_TRUE(differs);
}

// spec: SIM-5
TEST(SimSensor, noiseLevelAndDropoutsAsConfigured) {
  // Wall at x = 6: from x = 3 the horizontal ray along +x (azimuth 0, elevation 0) is 3 m long.
  SensorConfig cfg;
  cfg.outlier_fraction = 0.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(3.0, 3.05, 1.55);
  double sum = 0, sum2 = 0;
  int n = 0;
  const int frames = 400;
  DepthSensor s(cfg);
  for (int i = 0; i < frames; ++i)
    for (const Point3f& p : s.capture(test::furnishedRoom(), T, 0).points_B)
      if (std::abs(p.y()) < 1e-6 && std::abs(p.z()) < 1e-6 && p.x() > 0) {
        const double e = p.x() - 3.0;
        sum += e;
        sum2 += e * e;
        ++n;
      }
  ASSERT_GT(n, frames * 9 / 10);
  const double sigma = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sigma, cfg.range_noise_k * 9.0, 0.01);
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  // Without range noise every ray of the closed room returns, except the dropouts.
  cfg.range_noise_k = 0.0;
  DepthSensor d(cfg);
  const std::size_t rays = d.directionsB().size();
  ASSERT_EQ(DepthSensor(noiseFree()).capture(test::furnishedRoom(), T, 0).points_B.size(), rays);
  std::size_t points = 0;
  for (int i = 0; i < 100; ++i) points += d.capture(test::furnishedRoom(), T, 0).points_B.size();
  EXPECT_NEAR(1.0 - static_cast<double>(points) / (100.0 * static_cast<double>(rays)), cfg.dropout_fraction, 0.002);
}

}  // namespace
}  // namespace omnitopo::sim
