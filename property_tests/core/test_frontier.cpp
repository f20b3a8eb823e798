// Frontier candidate properties (spec/core.md FRONT-*).

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/core/frontier.h"
#include "property_tests/core/generators.h"

using namespace omnitopo;
using namespace omnitopo::testing;

namespace {
Descriptor fromVector(std::vector<float> r, float d_max = 5.0f) {
  return Descriptor::fromRanges(std::move(r), d_max).value();
}
int countKind(const std::vector<Interval>& v, IntervalKind k) {
  return static_cast<int>(std::count_if(v.begin(), v.end(), [&](const Interval& i) { return i.kind == k; }));
}
}  // namespace

// spec: FRONT-1
RC_GTEST_PROP(Frontier, emptyIntervalsAreExactlyTheWideMaximalRuns, ()) {
  const int n = *rc::gen::element(8, 36, 180);
  const Descriptor D = *genDescriptor(n, 5.0f);
  FrontierConfig cfg;
  cfg.phi_d_deg = *rc::gen::element(0.0, 10.0, 40.0);
  const auto ivs = traversableIntervals(D, cfg);
  std::vector<int> covered(static_cast<std::size_t>(n), 0);
  for (const Interval& iv : ivs) {
    if (iv.kind != IntervalKind::Empty) continue;
    const int w = intervalWidth(iv, n);
    RC_ASSERT(w * 360.0 / n > cfg.phi_d_deg);
    for (int k = 0; k < w; ++k) {
      RC_ASSERT(D.isEmptySector((iv.left + k) % n));
      covered[static_cast<std::size_t>((iv.left + k) % n)]++;
    }
    if (w < n) {  // maximal: bounded by non-empty sectors
      RC_ASSERT(!D.isEmptySector((iv.left - 1 + n) % n));
      RC_ASSERT(!D.isEmptySector((iv.right + 1) % n));
    }
  }
  // Every empty sector in a run wider than φ_d is covered exactly once; others not at all.
  for (int j = 0; j < n; ++j) {
    if (!D.isEmptySector(j)) {
      RC_ASSERT(covered[static_cast<std::size_t>(j)] == 0);
      continue;
    }
    int lo = 0, hi = 0;
    while (lo < n && D.isEmptySector((j - lo - 1 + n) % n)) ++lo;
    while (hi < n && D.isEmptySector((j + hi + 1) % n)) ++hi;
    const int run = std::min(n, lo + hi + 1);
    RC_ASSERT(covered[static_cast<std::size_t>(j)] == (run * 360.0 / n > cfg.phi_d_deg ? 1 : 0));
  }
}

// spec: FRONT-2
RC_GTEST_PROP(Frontier, discontinuitiesAreExactlyTheNeighbourJumps, ()) {
  const int n = *rc::gen::element(8, 36, 180);
  const Descriptor D = *genDescriptor(n, 5.0f);
  FrontierConfig cfg;
  cfg.tau_d = *rc::gen::element(0.5, 1.0, 2.0);
  const auto ivs = traversableIntervals(D, cfg);
  int expected = 0;
  for (int j = 0; j < n; ++j)
    if (std::abs(static_cast<double>(D[j]) - D[(j + 1) % n]) > cfg.tau_d) {
      ++expected;
      RC_ASSERT(std::count(ivs.begin(), ivs.end(), Interval{j, (j + 1) % n, IntervalKind::Discontinuity}) == 1);
    }
  RC_ASSERT(countKind(ivs, IntervalKind::Discontinuity) == expected);
  RC_ASSERT(std::is_sorted(ivs.begin(), ivs.end(), [](const Interval& a, const Interval& b) {
    return a.left != b.left ? a.left < b.left : a.kind < b.kind;
  }));
}

// spec: FRONT-3
TEST(Frontier, wrapFullCircleAndNothing) {
  const int n = 36;
  // A run through sector 0: sectors 34, 35, 0, 1 empty (40°).
  std::vector<float> r(n, 2.0f);
  for (int j : {34, 35, 0, 1}) r[j] = 5.0f;
  FrontierConfig cfg;
  auto ivs = traversableIntervals(fromVector(r), cfg);
  ASSERT_EQ(countKind(ivs, IntervalKind::Empty), 1);
  const Interval e =
      *std::find_if(ivs.begin(), ivs.end(), [](const Interval& i) { return i.kind == IntervalKind::Empty; });
  EXPECT_EQ(e.left, 34);
  EXPECT_EQ(e.right, 1);
  EXPECT_EQ(intervalWidth(e, n), 4);
  EXPECT_TRUE(intervalContains(e, 0, n));
  EXPECT_FALSE(intervalContains(e, 2, n));
  // All empty: one interval, the full circle, split into ceil(360 / 60) = 6 parts of 6 sectors.
  ivs = traversableIntervals(fromVector(std::vector<float>(n, 5.0f)), cfg);
  ASSERT_EQ(ivs.size(), 1u);
  EXPECT_EQ(intervalWidth(ivs[0], n), n);
  const auto parts = splitIntervals(ivs, n, cfg);
  ASSERT_EQ(parts.size(), 6u);
  for (const Interval& p : parts) EXPECT_EQ(intervalWidth(p, n), 6);
  // A uniform wall: no interval, no candidate.
  const Descriptor flat = fromVector(std::vector<float>(n, 3.0f));
  EXPECT_TRUE(traversableIntervals(flat, cfg).empty());
  EXPECT_TRUE(frontierCandidates(flat, SectorGeometry(n), Vec3::Zero(), std::nullopt, 0.6, cfg, {}).candidates.empty());
}

// spec: FRONT-4
RC_GTEST_PROP(Frontier, splitPartsAreEqualContiguousAndNarrowEnough, ()) {
  const int n = *rc::gen::element(36, 180, 360);
  FrontierConfig cfg;
  cfg.max_interval_deg = *rc::gen::element(5.0, 30.0, 60.0, 360.0);
  const int left = *rc::gen::inRange(0, n);
  const int width = *rc::gen::inRange(1, n + 1);
  const Interval iv{left, (left + width - 1) % n, IntervalKind::Empty};
  const auto parts = splitIntervals({iv}, n, cfg);
  int total = 0, lo = n, hi = 0;
  int expect_left = left;
  for (const Interval& p : parts) {
    const int w = intervalWidth(p, n);
    RC_ASSERT(p.left == expect_left);
    expect_left = (p.right + 1) % n;
    total += w;
    lo = std::min(lo, w);
    hi = std::max(hi, w);
    RC_ASSERT(w * 360.0 / n <= cfg.max_interval_deg + 1e-9 || w == 1);
  }
  RC_ASSERT(total == width);
  RC_ASSERT(hi - lo <= 1);
}

// spec: FRONT-5
RC_GTEST_PROP(Frontier, headingRuleDropsExactlyTheIntervalsHoldingTheHeading, ()) {
  const int n = 36;
  const Descriptor D = *genDescriptor(n, 5.0f);
  FrontierConfig cfg = FrontierConfig::paperLiteral();
  const double heading = *rc::gen::inRange(0, 3600) / 10.0 * std::numbers::pi / 180;
  const SectorGeometry g(n);
  const auto with = frontierCandidates(D, g, Vec3::Zero(), heading, 0.6, cfg, {});
  const auto without = frontierCandidates(D, g, Vec3::Zero(), std::nullopt, 0.6, cfg, {});
  const int hs = sectorOf(std::cos(heading), std::sin(heading), n);
  std::size_t holding = 0;
  for (const Interval& iv : without.intervals) holding += intervalContains(iv, hs, n) ? 1 : 0;
  RC_ASSERT(with.dropped_heading == holding);
  RC_ASSERT(with.candidates.size() + holding == without.candidates.size());
  for (const Candidate& c : with.candidates) RC_ASSERT(!intervalContains(c.interval, hs, n));
}

// spec: FRONT-6
RC_GTEST_PROP(Frontier, midpointPlacementIsEquationThree, ()) {
  const int n = 36;
  const Descriptor D = *genDescriptor(n, 5.0f);
  FrontierConfig cfg = FrontierConfig::paperLiteral();
  const Vec3 node(*rc::gen::inRange(-50, 50) * 0.1, *rc::gen::inRange(-50, 50) * 0.1, 1.2);
  const auto out = frontierCandidates(D, SectorGeometry(n), node, std::nullopt, 0.6, cfg, {});
  RC_ASSERT(out.candidates.size() == out.intervals.size());
  const double w = 2 * std::numbers::pi / n;
  for (const Candidate& c : out.candidates) {
    const double al = (c.interval.left + 0.5) * w, ar = (c.interval.right + 0.5) * w;
    const double x = 0.5 * (D[c.interval.left] * std::cos(al) + D[c.interval.right] * std::cos(ar));
    const double y = 0.5 * (D[c.interval.left] * std::sin(al) + D[c.interval.right] * std::sin(ar));
    RC_ASSERT(std::abs(c.position_W.x() - node.x() - x) < 1e-9);
    RC_ASSERT(std::abs(c.position_W.y() - node.y() - y) < 1e-9);
    RC_ASSERT(c.position_W.z() == node.z());
  }
}

// spec: FRONT-7 FRONT-8
RC_GTEST_PROP(Frontier, clearancePlacementIsFreeReachableAndMerged, ()) {
  const int n = 90;
  const Descriptor D = *genDescriptor(n, 5.0f);
  const SectorGeometry g(n);
  FrontierConfig cfg;
  VisibilityConfig vis;
  const Vec3 node(1, -2, 1);
  const auto out = frontierCandidates(D, g, node, std::nullopt, 0.6, cfg, vis);
  for (std::size_t i = 0; i < out.candidates.size(); ++i) {
    const Eigen::Vector2d rel = out.candidates[i].offset_C;
    RC_ASSERT(out.candidates[i].position_W.z() == node.z());
    RC_ASSERT((out.candidates[i].position_W.head<2>() - node.head<2>() - rel).norm() < 1e-12);
    RC_ASSERT(rel.norm() >= cfg.min_distance - 1e-9);
    RC_ASSERT(obstacleClearance(D, g, rel.x(), rel.y()) >= cfg.clearance);
    RC_ASSERT(sightLine(D, g, Vec3::Zero(), Vec3(rel.x(), rel.y(), 0), 0.6, vis) == Sight::Clear);
    for (std::size_t k = 0; k < i; ++k)
      RC_ASSERT((out.candidates[k].position_W - out.candidates[i].position_W).head<2>().norm() >= cfg.merge_distance);
  }
  RC_ASSERT(out.candidates.size() + out.dropped_placement + out.merged + out.dropped_heading == out.intervals.size());
}

// spec: FRONT-7
RC_GTEST_PROP(Frontier, aWideFreeOpeningAlwaysGetsACandidate, ()) {
  // Completeness, not only soundness: returns no nearer than 1.5 m and an opening of 40-120 degrees with no
  // return at all. A point 1 m out on the opening's middle bearing is a witness (clearance >= 0.5 m from every
  // return, a clear corridor), so the opening must yield a kept candidate; merging is off so that none is lost
  // to a neighbour. A generator that drops every candidate passes the soundness properties above, not this one.
  const int n = 90;  // 4 degree sectors
  const int width = *rc::gen::inRange(10, 31);
  const int left = *rc::gen::inRange(0, n);
  std::vector<float> r(n);
  for (int j = 0; j < n; ++j) r[j] = static_cast<float>(*rc::gen::inRange(150, 500)) * 0.01f;
  for (int k = 0; k < width; ++k) r[(left + k) % n] = 5.0f;
  const Descriptor D = fromVector(r);
  const SectorGeometry g(n);
  FrontierConfig cfg;
  cfg.merge_distance = 0.0;
  VisibilityConfig vis;
  const double mid = (left + 0.5 * width) * 2 * std::numbers::pi / n;
  const Eigen::Vector2d witness(std::cos(mid), std::sin(mid));
  RC_PRE(obstacleClearance(D, g, witness.x(), witness.y()) >= cfg.clearance);
  RC_PRE(sightLine(D, g, Vec3::Zero(), Vec3(witness.x(), witness.y(), 0), 0.6, vis) == Sight::Clear);
  const auto out = frontierCandidates(D, g, Vec3(1, -2, 1), std::nullopt, 0.6, cfg, vis);
  bool found = false;  // a kept candidate standing for (part of) the opening
  for (const Candidate& c : out.candidates)
    for (int k = 0; k < width && !found; ++k) found = intervalContains(c.interval, (left + k) % n, n);
  RC_ASSERT(found);
}

// spec: FRONT-7
TEST(Frontier, openingBesideAWallGetsACandidateWithClearance) {
  // A corridor 2 m wide along +x (walls at y = ±1), open ahead: the candidate must keep 0.4 m from both walls.
  const int n = 180;
  std::vector<float> r(n);
  for (int j = 0; j < n; ++j) {
    const double a = (j + 0.5) * 2 * std::numbers::pi / n;
    const double s = std::abs(std::sin(a));
    r[j] = s < 1e-9 ? 5.0f : static_cast<float>(std::min(5.0, 1.0 / s));
  }
  const Descriptor D = fromVector(r);
  const auto out = frontierCandidates(D, SectorGeometry(n), Vec3::Zero(), std::nullopt, 0.6, FrontierConfig{}, {});
  ASSERT_FALSE(out.candidates.empty());
  for (const Candidate& c : out.candidates) EXPECT_LE(std::abs(c.position_W.y()), 0.6 + 1e-9);
}

// spec: FRONT-9
TEST(Frontier, badConfigNamesTheField) {
  FrontierConfig c;
  c.tau_d = 0;
  EXPECT_EQ(c.validate().error().where, "frontier.tau_d");
  c = {};
  c.max_interval_deg = 0;
  EXPECT_EQ(c.validate().error().where, "frontier.max_interval_deg");
  c = {};
  c.step = -1;
  EXPECT_EQ(c.validate().error().where, "frontier.step");
  c = {};
  c.merge_distance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(c.validate().error().where, "frontier.merge_distance");
}
