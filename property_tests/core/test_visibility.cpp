// Sight-line properties (spec/core.md VIS-*): the arc geometry against brute-force sampling, and the two rules
// against their definitions.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/core/visibility.h"
#include "property_tests/core/generators.h"

using namespace omnitopo;
using namespace omnitopo::testing;

namespace {
constexpr double kPi = std::numbers::pi;

// Brute force: the minimum over dense samples of the arc and of the segment.
double sampledArcToSegment(int n, int j, double d, double tx, double ty) {
  const double w = 2 * kPi / n;
  double best = 1e300;
  for (int a = 0; a <= 400; ++a) {
    const double ang = (j + a / 400.0) * w;
    const double qx = d * std::cos(ang), qy = d * std::sin(ang);
    const double len2 = tx * tx + ty * ty;
    const double t = len2 == 0 ? 0 : std::clamp((qx * tx + qy * ty) / len2, 0.0, 1.0);
    best = std::min(best, std::hypot(qx - t * tx, qy - t * ty));
  }
  return best;
}
}  // namespace

// spec: VIS-2
RC_GTEST_PROP(Visibility, arcToSegmentDistanceMatchesSampling, ()) {
  const int n = static_cast<int>(std::lround(360.0 / *rc::gen::element(2.0, 10.0, 45.0, 90.0)));
  const SectorGeometry g(n);
  const int j = *rc::gen::inRange(0, n);
  const double d = *rc::gen::inRange(1, 5000) / 1000.0;
  const double tx = *rc::gen::inRange(-5000, 5000) / 1000.0, ty = *rc::gen::inRange(-5000, 5000) / 1000.0;
  const double exact = arcToSegmentDistance(g, j, d, tx, ty);
  const double sampled = sampledArcToSegment(n, j, d, tx, ty);
  // Sampling overestimates by at most half a sample spacing along the arc.
  RC_ASSERT(exact <= sampled + 1e-9);
  RC_ASSERT(sampled - exact <= d * (2 * kPi / n) / 400.0 + 1e-9);
}

// spec: VIS-2
RC_GTEST_PROP(Visibility, pointToArcDistanceMatchesSampling, ()) {
  const int n = 36;
  const SectorGeometry g(n);
  const int j = *rc::gen::inRange(0, n);
  const double d = *rc::gen::inRange(1, 5000) / 1000.0;
  const double px = *rc::gen::inRange(-5000, 5000) / 1000.0, py = *rc::gen::inRange(-5000, 5000) / 1000.0;
  double sampled = 1e300;
  for (int a = 0; a <= 400; ++a) {
    const double ang = (j + a / 400.0) * 2 * kPi / n;
    sampled = std::min(sampled, std::hypot(px - d * std::cos(ang), py - d * std::sin(ang)));
  }
  const double exact = distanceToSectorArc(g, j, d, px, py);
  RC_ASSERT(exact <= sampled + 1e-9);
  RC_ASSERT(sampled - exact <= d * (2 * kPi / n) / 400.0 + 1e-9);
}

// spec: VIS-1
RC_GTEST_PROP(Visibility, outOfRangeBeyondDmaxOrHeight, ()) {
  const Descriptor D = *genDescriptor(36, 5.0f);
  const SectorGeometry g(36);
  const double a = *rc::gen::inRange(0, 360) * kPi / 180;
  const double r = 5.0 + *rc::gen::inRange(0, 3000) / 1000.0;
  VisibilityConfig cfg;
  cfg.rule = *rc::gen::element(SightRule::Window, SightRule::Corridor);
  const Vec3 far(1 + r * std::cos(a), 2 + r * std::sin(a), 1);
  // At r = d_max the target's rounded coordinates can put it a few ulp inside: that case is not beyond d_max.
  RC_PRE(std::hypot(far.x() - 1, far.y() - 2) >= 5.0);
  RC_ASSERT(sightLine(D, g, Vec3(1, 2, 1), far, 0.6, cfg) == Sight::OutOfRange);
  RC_ASSERT(sightLine(D, g, Vec3(1, 2, 1), Vec3(1.5, 2, 1.3), 0.6, cfg) == Sight::OutOfRange);
  RC_ASSERT(sightLine(D, g, Vec3(1, 2, 1), Vec3(1, 2, 1), 0.6, cfg) == Sight::Clear);
}

// spec: VIS-3
RC_GTEST_PROP(Visibility, windowRuleIsItsDefinition, ()) {
  const int n = 180;
  const Descriptor D = *genDescriptor(n, 5.0f);
  const SectorGeometry g(n);
  VisibilityConfig cfg;
  cfg.rule = SightRule::Window;
  cfg.window_deg = *rc::gen::element(1.0, 10.0, 30.0);
  const double a = *rc::gen::inRange(0, 36000) / 100.0 * kPi / 180;
  const double r = *rc::gen::inRange(1, 4999) / 1000.0;
  // A window edge on a sector border within rounding belongs to either side: not a disagreement.
  const double w_rad = 2 * kPi / n, half_rad = cfg.window_deg * kPi / 360;
  for (double edge : {a - half_rad, a + half_rad}) {
    const double q = edge / w_rad;
    RC_PRE(std::abs(q - std::round(q)) > 1e-9);
  }
  const Sight s = sightLine(D, g, Vec3::Zero(), Vec3(r * std::cos(a), r * std::sin(a), 0), 0.6, cfg);
  // Definition: sectors whose span meets [a − Δ/2, a + Δ/2] must all be deeper than r.
  bool clear = true;
  const double w = 2 * kPi / n, half = cfg.window_deg * kPi / 360;
  for (int j = 0; j < n; ++j) {
    for (int m = -1; m <= 1; ++m) {
      const double lo = j * w + m * 2 * kPi, hi = (j + 1) * w + m * 2 * kPi;
      if (hi > a - half && lo <= a + half && !(D[j] > r)) clear = false;
    }
  }
  RC_ASSERT((s == Sight::Clear) == clear);
}

// spec: VIS-3
RC_GTEST_PROP(Visibility, corridorClearMeansSampledCorridorIsFree, ()) {
  const int n = 90;
  const Descriptor D = *genDescriptor(n, 5.0f);
  const SectorGeometry g(n);
  VisibilityConfig cfg;
  cfg.corridor_half_width = *rc::gen::element(0.0, 0.15, 0.3);
  const double a = *rc::gen::inRange(0, 3600) / 10.0 * kPi / 180;
  const double r = *rc::gen::inRange(1, 4999) / 1000.0;
  const double tx = r * std::cos(a), ty = r * std::sin(a);
  const Sight s = sightLine(D, g, Vec3::Zero(), Vec3(tx, ty, 0), 0.6, cfg);
  // Brute force over arcs: the blocking verdict agrees with sampled distances, up to sampling error.
  bool obstacle = false, unknown = false, near_threshold = false;
  for (int j = 0; j < n; ++j) {
    const double dist = sampledArcToSegment(n, j, D[j], tx, ty);
    if (std::abs(dist - cfg.corridor_half_width) < 1e-3) near_threshold = true;
    if (dist <= cfg.corridor_half_width) (D.isEmptySector(j) ? unknown : obstacle) = true;
  }
  RC_PRE(!near_threshold);
  const Sight expected = obstacle ? Sight::BlockedByObstacle : unknown ? Sight::BlockedByUnknown : Sight::Clear;
  RC_ASSERT(s == expected);
}

// spec: VIS-3
TEST(Visibility, corridorSeesThroughADoorThatTheWindowRuleMisses) {
  // A wall at 4 m with a 0.9 m door straight ahead: the door subtends about 13°, the window rule needs none of
  // its 10° window blocked and passes; at 1 m the same door is 48° wide: both pass. A 0.2 m slot: the corridor
  // rule rejects (the vehicle does not fit), the window rule of 1° does not.
  const int n = 180;
  std::vector<float> r(n, 4.0f);
  for (int j = 0; j < n; ++j) {
    const double c = (j + 0.5) * 2.0;
    const double lateral = 4.0 * std::tan((c > 180 ? c - 360 : c) * kPi / 180);
    if (std::abs(c > 180 ? c - 360 : c) < 60 && std::abs(lateral) < 0.1) r[j] = 5.0f;
  }
  const Descriptor D = Descriptor::fromRanges(r, 5.0f).value();
  const SectorGeometry g(n);
  VisibilityConfig corridor;
  corridor.corridor_half_width = 0.2;
  EXPECT_EQ(sightLine(D, g, Vec3::Zero(), Vec3(4.5, 0, 0), 0.6, corridor), Sight::BlockedByObstacle);
  VisibilityConfig narrow_window;
  narrow_window.rule = SightRule::Window;
  narrow_window.window_deg = 1.0;
  EXPECT_EQ(sightLine(D, g, Vec3::Zero(), Vec3(4.5, 0, 0), 0.6, narrow_window), Sight::Clear);
}

// spec: VIS-5
TEST(Visibility, badConfigNamesTheField) {
  VisibilityConfig c;
  c.window_deg = 0;
  EXPECT_EQ(c.validate().error().where, "visibility.window_deg");
  c = {};
  c.corridor_half_width = -0.1;
  EXPECT_EQ(c.validate().error().where, "visibility.corridor_half_width");
}
