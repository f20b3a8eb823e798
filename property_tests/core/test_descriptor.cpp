// Descriptor properties (spec/core.md DESC-*): the fast descriptor equals the naive reference on clouds with
// NaN, Inf, duplicates and points on sector borders, under arbitrary attitudes.

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/core/descriptor.h"
#include "omnitopo/core/sector_math.h"
#include "property_tests/core/generators.h"
#include "property_tests/core/reference_descriptor.h"

using namespace omnitopo;
using namespace omnitopo::testing;

// spec: DESC-1
TEST(Descriptor, sectorConventionAtBordersAndWrap) {
  // 2° sectors: bearing 0 is sector 0, just below 360° is the last, 90° starts sector 45, 180° starts 90.
  EXPECT_EQ(sectorOf(1.0, 0.0, 180), 0);
  EXPECT_EQ(sectorOf(1.0, -1e-12, 180), 179);
  EXPECT_EQ(sectorOf(0.0, 1.0, 180), 45);
  EXPECT_EQ(sectorOf(-1.0, 0.0, 180), 90);
  EXPECT_EQ(sectorOf(-1.0, -0.0, 180), 90);
  EXPECT_EQ(sectorOf(0.0, -1.0, 180), 135);
  EXPECT_EQ(sectorOf(1.0, 1.0, 4), 0);  // 45° lies inside sector 0 of four 90° sectors
  // A bearing that rounds up to 2π wraps to sector 0.
  EXPECT_EQ(sectorOf(1.0, -1e-300, 180), 0);
}

// spec: DESC-1
RC_GTEST_PROP(Descriptor, sectorHoldsItsBearing, (int xm, int ym)) {
  RC_PRE(xm != 0 || ym != 0);
  const int n = static_cast<int>(std::lround(360.0 / *genSectorDeg()));
  const double x = xm / 997.0, y = ym / 991.0;
  const int j = sectorOf(x, y, n);
  RC_ASSERT(j >= 0);
  RC_ASSERT(j < n);
  double a = std::atan2(y, x);
  if (a < 0) a += 2 * std::numbers::pi;
  const double w = 2 * std::numbers::pi / n;
  RC_ASSERT(a >= j * w - 1e-12);
  RC_ASSERT(a < (j + 1) * w + 1e-12);
}

// spec: DESC-2
TEST(Descriptor, polynomialArctangentStaysWithinItsBound) {
  double worst = 0.0;
  for (int k = 0; k <= 2000000; ++k) {
    const double t = k / 2000000.0;
    worst = std::max(worst, std::abs(sector_math::atanUnit(t) - std::atan(t)));
  }
  EXPECT_LT(worst, 1.2e-5);
  EXPECT_LT(worst * 5.0, sector_math::kAtanErrorBound);
}

// spec: DESC-2
RC_GTEST_PROP(Descriptor, fastSectorEqualsExactSector, ()) {
  const int n = 360 / static_cast<int>(*rc::gen::element(1, 2, 3, 4, 5, 10, 45, 90, 180));
  const sector_math::FastSector fast(n);
  const auto pts = *rc::gen::container<std::vector<std::pair<int, int>>>(
      200, rc::gen::pair(rc::gen::inRange(-100000, 100000), rc::gen::inRange(-100000, 100000)));
  for (auto [xi, yi] : pts) {
    if (xi == 0 && yi == 0) continue;
    const double x = xi / 7919.0, y = yi / 7907.0;
    RC_ASSERT(fast.sector(x, y) == sector_math::exactSector(x, y, n));
  }
  for (int k = 0; k < n; ++k) {  // exactly on the borders, and a hair either side
    const double a = k * 2 * std::numbers::pi / n;
    for (double eps : {-1e-9, 0.0, 1e-9}) {
      const double x = std::cos(a + eps), y = std::sin(a + eps);
      RC_ASSERT(fast.sector(x, y) == sector_math::exactSector(x, y, n));
    }
  }
}

// spec: DESC-3 DESC-6
RC_GTEST_PROP(Descriptor, equalsNaiveReference, ()) {
  const DescriptorConfig cfg = *genDescriptorConfig();
  const auto cloud = *genCloud(cfg);
  const Eigen::Matrix3d R = *genRotation();
  const auto result = makeDescriptor(cloud, R, cfg);
  RC_ASSERT(result.ok());
  const Descriptor& D = result.value().descriptor;
  RC_ASSERT(D.size() == cfg.sectorCount());
  RC_ASSERT(D.ranges() == naiveRanges(cloud, R, cfg));
  for (float d : D.ranges()) {
    RC_ASSERT(d > 0.0f);
    RC_ASSERT(d <= static_cast<float>(cfg.d_max));
  }
}

// spec: DESC-4 DESC-5
RC_GTEST_PROP(Descriptor, everyPointCountedOnceAndNonFiniteNeverBinned, ()) {
  const DescriptorConfig cfg = *genDescriptorConfig();
  auto cloud = *genCloud(cfg);
  const auto clean = makeDescriptor(cloud, Eigen::Matrix3d::Identity(), cfg).value();
  RC_ASSERT(clean.stats.total() == cloud.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::size_t before = clean.stats.non_finite;
  cloud.insert(cloud.begin(), {Point3f(nan, 1, 0), Point3f(1, std::numeric_limits<float>::infinity(), 0)});
  const auto dirty = makeDescriptor(cloud, Eigen::Matrix3d::Identity(), cfg).value();
  RC_ASSERT(dirty.stats.non_finite == before + 2);
  RC_ASSERT(dirty.descriptor == clean.descriptor);
  RC_ASSERT(dirty.stats.binned == clean.stats.binned);
}

// spec: DESC-4
TEST(Descriptor, pointsOnTheLimitsAreExcluded) {
  DescriptorConfig cfg;  // h = 0.6, d_max = 5, min_range = 0.01
  cfg.min_support = 1;
  const std::vector<Point3f> pts{{1, 0, 0.3f}, {1, 0, -0.3f}, {5, 0, 0}, {0, 0, 0}, {0.005f, 0, 0}, {2, 0, 0.29f}};
  const auto r = makeDescriptor(pts, Eigen::Matrix3d::Identity(), cfg).value();
  EXPECT_EQ(r.stats.out_of_height, 2u);
  EXPECT_EQ(r.stats.out_of_range, 1u);
  EXPECT_EQ(r.stats.too_close, 2u);
  EXPECT_EQ(r.stats.binned, 1u);
  EXPECT_FLOAT_EQ(r.descriptor[0], 2.0f);
  for (int j = 1; j < r.descriptor.size(); ++j) EXPECT_EQ(r.descriptor[j], 5.0f);
}

// spec: DESC-6
TEST(Descriptor, virtualFrameUndoesAttitudeButNotPosition) {
  // A body rolled 90° sees a wall 2 m east of it along its own −z axis... the descriptor is the world's view.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d world_dir(2, 0, 0);
  const Eigen::Vector3d body = R.transpose() * world_dir;
  const std::vector<Point3f> pts{body.cast<float>()};
  DescriptorConfig cfg;
  cfg.min_support = 1;
  const auto r = makeDescriptor(pts, R, cfg).value();
  EXPECT_NEAR(r.descriptor[0], 2.0f, 1e-5);
}

// spec: DESC-3
TEST(Descriptor, aLoneOutlierDoesNotBecomeTheSectorsDepth) {
  // A wall 3 m ahead seen by five rays, and one outlier at 0.2 m in the same sector.
  std::vector<Point3f> pts{
      {3.0f, 0.01f, 0}, {3.0f, 0.02f, 0.1f}, {3.0f, 0.03f, -0.1f}, {3.0f, 0.04f, 0}, {0.2f, 0.001f, 0}};
  DescriptorConfig cfg;
  EXPECT_EQ(cfg.min_support, 2);
  EXPECT_NEAR(makeDescriptor(pts, Eigen::Matrix3d::Identity(), cfg).value().descriptor[0], 3.0f, 1e-4);
  cfg.min_support = 1;  // the paper's minimum takes the outlier
  EXPECT_NEAR(makeDescriptor(pts, Eigen::Matrix3d::Identity(), cfg).value().descriptor[0], 0.2f, 1e-5);
  cfg.min_support = 6;  // fewer points than the support: empty
  EXPECT_EQ(makeDescriptor(pts, Eigen::Matrix3d::Identity(), cfg).value().descriptor[0], 5.0f);
  cfg.min_support = 0;
  EXPECT_EQ(cfg.validate().error().where, "descriptor.min_support");
}

// spec: DESC-3
TEST(Descriptor, scatteredReturnsNeedAgreementToCount) {
  DescriptorConfig cfg;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // Two outliers in an empty sector, 1.3 m apart: no agreement, the sector stays empty.
  std::vector<Point3f> pts{{0.25f, 0.001f, 0}, {1.55f, 0.01f, 0}};
  EXPECT_EQ(makeDescriptor(pts, I, cfg).value().descriptor[0], 5.0f);
  // Two returns that agree (0.05 m apart) are an obstacle.
  pts = {{0.25f, 0.001f, 0}, {0.30f, 0.002f, 0}};
  EXPECT_NEAR(makeDescriptor(pts, I, cfg).value().descriptor[0], 0.30f, 1e-5);
  // An outlier in front of a wall does not hide the wall, nor become it.
  pts = {{0.4f, 0.001f, 0}, {3.0f, 0.01f, 0}, {3.05f, 0.02f, 0}, {3.1f, 0.03f, 0}};
  EXPECT_NEAR(makeDescriptor(pts, I, cfg).value().descriptor[0], 3.05f, 1e-3);
  cfg.support_abs = -1.0;
  EXPECT_EQ(cfg.validate().error().where, "descriptor.support_abs");
  cfg.support_abs = 0.1;
  cfg.support_rel = NAN;
  EXPECT_EQ(cfg.validate().error().where, "descriptor.support_rel");
}

// spec: DESC-7
TEST(Descriptor, badConfigNamesTheField) {
  auto fieldOf = [](DescriptorConfig c) { return c.validate().error().where; };
  DescriptorConfig c;
  c.sector_deg = 7.0;
  EXPECT_EQ(fieldOf(c), "descriptor.sector_deg");
  EXPECT_NE(c.validate().error().message.find("does not divide 360"), std::string::npos);
  c = {};
  c.sector_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fieldOf(c), "descriptor.sector_deg");
  c = {};
  c.height = 0.0;
  EXPECT_EQ(fieldOf(c), "descriptor.height");
  c = {};
  c.d_max = -1.0;
  EXPECT_EQ(fieldOf(c), "descriptor.d_max");
  c = {};
  c.min_range = 6.0;
  EXPECT_EQ(fieldOf(c), "descriptor.min_range");
  EXPECT_FALSE(makeDescriptor({}, Eigen::Matrix3d::Identity(), c).ok());
  EXPECT_FALSE(makeDescriptor({}, Eigen::Matrix3d::Zero(), DescriptorConfig{}).ok());
  EXPECT_EQ(makeDescriptor({}, 2.0 * Eigen::Matrix3d::Identity(), DescriptorConfig{}).error().where, "frame.T_W_B");
}

// spec: DESC-3 DESC-7
RC_GTEST_PROP(Descriptor, fromRangesRejectsWrongEntries, (int bad_index)) {
  const Descriptor good = *genDescriptor(36, 5.0f);
  auto r = good.ranges();
  const std::size_t k = static_cast<std::size_t>(std::abs(bad_index % 36));
  r[k] = *rc::gen::element(0.0f, -1.0f, 5.5f, std::numeric_limits<float>::quiet_NaN(),
                           std::numeric_limits<float>::infinity());
  const auto res = Descriptor::fromRanges(r, 5.0f);
  RC_ASSERT(!res.ok());
  RC_ASSERT(res.error().where == "descriptor[" + std::to_string(k) + "]");
  RC_ASSERT(!Descriptor::fromRanges({}, 5.0f).ok());
}

// spec: DESC-3
TEST(Descriptor, emptyCloudGivesAllDmax) {
  const auto r = makeDescriptor({}, Eigen::Matrix3d::Identity(), DescriptorConfig{}).value();
  EXPECT_EQ(r.descriptor.size(), 180);
  for (float d : r.descriptor.ranges()) EXPECT_EQ(d, 5.0f);
  EXPECT_EQ(r.stats.total(), 0u);
}
