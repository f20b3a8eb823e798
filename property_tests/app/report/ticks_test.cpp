// Tests of app/report/ticks.h: 1-2-5 steps, ticks inside the range, labels without noise.
#include "omnitopo/app/report/ticks.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

namespace omnitopo::report {
namespace {

TEST(Ticks, stepsAreOneTwoFive) {
  EXPECT_DOUBLE_EQ(niceStep(10.0, 5), 2.0);
  EXPECT_DOUBLE_EQ(niceStep(100.0, 5), 20.0);
  EXPECT_DOUBLE_EQ(niceStep(1.0, 4), 0.5);
  EXPECT_DOUBLE_EQ(niceStep(120.0, 12), 10.0);
  EXPECT_DOUBLE_EQ(niceStep(0.03, 3), 0.01);
  EXPECT_DOUBLE_EQ(niceStep(7000.0, 6), 2000.0);
}

TEST(Ticks, coverageAxis) {
  const std::vector<double> t = niceTicks({0.0, 100.0}, 5);
  ASSERT_EQ(t.size(), 6U);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_DOUBLE_EQ(t[i], 20.0 * static_cast<double>(i));
}

TEST(Ticks, rangeWidensToSteps) {
  const AxisRange r = niceRange({3.2, 287.0}, 6);
  EXPECT_DOUBLE_EQ(r.min, 0.0);
  EXPECT_DOUBLE_EQ(r.max, 300.0);
  const AxisRange flat = niceRange({5.0, 5.0}, 5);
  EXPECT_LT(flat.min, 5.0);
  EXPECT_GT(flat.max, 5.0);
}

TEST(Ticks, labels) {
  EXPECT_EQ(formatTick(20.0, 20.0), "20");
  EXPECT_EQ(formatTick(0.5, 0.5), "0.5");
  EXPECT_EQ(formatTick(-1e-17, 0.1), "0.0");
  EXPECT_EQ(formatTick(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(formatTick(-40.0, 20.0), "-40");
}

RC_GTEST_PROP(Ticks, ticksAreEvenMultiplesInsideTheRange, ()) {
  const double lo = *rc::gen::inRange(-100000, 100000) / 10.0;
  const double span = std::pow(10.0, *rc::gen::inRange(-30, 50) / 10.0);
  const int target = *rc::gen::inRange(2, 12);
  const AxisRange r{lo, lo + span};
  const double step = niceStep(span, target);
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  RC_ASSERT(std::abs(mantissa - 1.0) < 1e-6 || std::abs(mantissa - 2.0) < 1e-6 || std::abs(mantissa - 5.0) < 1e-6);
  const std::vector<double> t = niceTicks(r, target);
  RC_ASSERT(t.size() >= 1U);
  RC_ASSERT(t.size() <= static_cast<std::size_t>(target) + 1U);
  for (std::size_t i = 0; i < t.size(); ++i) {
    RC_ASSERT(t[i] >= r.min - step * 1e-6);
    RC_ASSERT(t[i] <= r.max + step * 1e-6);
    RC_ASSERT(std::abs(t[i] / step - std::round(t[i] / step)) < 1e-6);
    if (i > 0) RC_ASSERT(std::abs(t[i] - t[i - 1] - step) < step * 1e-6);
  }
}

}  // namespace
}  // namespace omnitopo::report
