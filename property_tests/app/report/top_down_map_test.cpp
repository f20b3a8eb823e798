// Tests of app/report/top_down_map.h: square pixels and y up, cells and nodes drawn where the transform says,
// the image fits the size limit, and bad input names the field.
#include "omnitopo/app/report/top_down_map.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "omnitopo/app/report/colour.h"
#include "property_tests/app/report/png_probe.h"

namespace omnitopo::report {
namespace {

using test::PngProbe;

/// A 10 x 4 m corridor at 0.1 m: walls along y < 0.5 and y >= 3.5, a 1 m box at x 3..4, y 0.5..1.5; the left half
/// of the free space observed.
TopDownMap corridor() {
  TopDownMap m;
  m.title = "corridor";
  m.bounds = Bounds2{{0.0, 0.0}, {10.0, 4.0}};
  OccupancySlice r;
  r.origin = {0.0, 0.0};
  r.resolution_m = 0.1;
  r.width = 100;
  r.height = 40;
  r.cells.assign(4000, cell::kFree);
  for (int iy = 0; iy < 40; ++iy) {
    for (int ix = 0; ix < 100; ++ix) {
      std::uint8_t& c = r.cells[static_cast<std::size_t>(iy) * 100 + ix];
      const bool wall = iy < 5 || iy >= 35 || (ix >= 30 && ix < 40 && iy < 15);
      c = wall ? cell::kOccupied : ix < 50 ? cell::kObserved : cell::kFree;
    }
  }
  m.raster = r;
  m.trajectory = {{0.5, 2.0}, {2.0, 2.0}, {4.5, 2.5}, {6.0, 2.0}};
  m.edges = {{{0.5, 2.0}, {2.5, 2.0}}, {{2.5, 2.0}, {5.0, 2.0}}};
  m.waypoints = {{2.5, 2.0}, {5.0, 2.0}};
  m.frontiers = {{8.0, 2.0}};
  m.start = Point2{0.5, 2.0};
  m.removed = {{9.0, 3.0}};
  return m;
}

bool near(test::Pixel p, Rgb c, int tol = 10) {
  return std::abs(p.r - static_cast<int>(std::lround(c.r * 255))) <= tol &&
         std::abs(p.g - static_cast<int>(std::lround(c.g * 255))) <= tol &&
         std::abs(p.b - static_cast<int>(std::lround(c.b * 255))) <= tol;
}

test::Pixel pixelAt(const PngProbe& png, const MapView& v, Point2 p_W) {
  const Point2 px = v.toPixel(p_W);
  return png.at(static_cast<int>(px.x), static_cast<int>(px.y));
}

class TopDownMapTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::freshTempDir("top_down_map"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST(MapView, yUpAndSquarePixels) {
  const MapView v{{{-5.0, 10.0}, {15.0, 20.0}}, 8.0, 70.0, 48.0};
  const Point2 top_left = v.toPixel({-5.0, 20.0});
  EXPECT_DOUBLE_EQ(top_left.x, 70.0);
  EXPECT_DOUBLE_EQ(top_left.y, 48.0);
  const Point2 bottom_right = v.toPixel({15.0, 10.0});
  EXPECT_DOUBLE_EQ(bottom_right.x, 70.0 + 20.0 * 8.0);
  EXPECT_DOUBLE_EQ(bottom_right.y, 48.0 + 10.0 * 8.0);
  // Up in the world is up in the picture (smaller image y).
  EXPECT_LT(v.toPixel({0.0, 15.0}).y, v.toPixel({0.0, 12.0}).y);
  EXPECT_GT(v.toPixel({3.0, 15.0}).x, v.toPixel({1.0, 15.0}).x);
}

TEST_F(TopDownMapTest, corridorFillsTheLongSideWithSquarePixels) {
  const Result<MapLayout> l = layoutTopDownMap(corridor());
  ASSERT_TRUE(l.ok()) << l.error().describe();
  const MapLayout& m = l.value();
  EXPECT_LE(std::max(m.width_px, m.height_px), 1400);
  EXPECT_GE(m.width_px, 1300);
  EXPECT_GT(m.width_px, m.height_px);
  EXPECT_DOUBLE_EQ(m.view.world.min.x, 0.0);
  EXPECT_DOUBLE_EQ(m.view.world.max.y, 4.0);
  const Point2 a = m.view.toPixel({0.0, 0.0});
  const Point2 b = m.view.toPixel({10.0, 4.0});
  EXPECT_NEAR((b.x - a.x) / (a.y - b.y), 10.0 / 4.0, 1e-9);
  EXPECT_GE(a.x, 0.0);
  EXPECT_LE(b.x, m.width_px);
  EXPECT_GE(b.y, 0.0);
  EXPECT_LE(a.y, m.height_px);
}

TEST_F(TopDownMapTest, tunnelAndNarrowMapsFit) {
  TopDownMap tunnel;
  tunnel.bounds = Bounds2{{0.0, 0.0}, {120.0, 53.0}};
  tunnel.waypoints = {{10.0, 10.0}};
  const Result<MapLayout> t = layoutTopDownMap(tunnel);
  ASSERT_TRUE(t.ok());
  EXPECT_LE(std::max(t.value().width_px, t.value().height_px), 1400);
  EXPECT_GE(t.value().width_px, 1300);

  TopDownMap tall;
  tall.bounds = Bounds2{{0.0, 0.0}, {2.0, 30.0}};
  tall.max_long_side_px = 800;
  const Result<MapLayout> n = layoutTopDownMap(tall);
  ASSERT_TRUE(n.ok());
  EXPECT_LE(n.value().height_px, 800);
  EXPECT_GE(n.value().height_px, 700);
  EXPECT_GE(n.value().width_px, 500);  // room for title and legend
  const Point2 a = n.value().view.toPixel({0.0, 0.0});
  const Point2 b = n.value().view.toPixel({2.0, 30.0});
  EXPECT_NEAR((b.x - a.x) / (a.y - b.y), 2.0 / 30.0, 1e-9);
}

TEST_F(TopDownMapTest, cellsAndNodesAreDrawnWhereTheTransformSays) {
  const TopDownMap m = corridor();
  const std::string out = path("corridor.png");
  const Status st = drawTopDownMap(m, out);
  ASSERT_TRUE(st.ok()) << st.error().describe();
  ASSERT_TRUE(test::hasPngSignature(out));
  const Result<MapLayout> l = layoutTopDownMap(m);
  ASSERT_TRUE(l.ok());
  const PngProbe png(out);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), l.value().width_px);
  EXPECT_EQ(png.height(), l.value().height_px);
  const MapView& v = l.value().view;
  // Wall at the bottom (y 0..0.5) and the box (x 3..4, y 0.5..1.5) are dark; y up, so the box is near the bottom.
  EXPECT_LT(pixelAt(png, v, {7.0, 0.25}).luma(), 90);
  EXPECT_LT(pixelAt(png, v, {3.5, 1.0}).luma(), 90);
  EXPECT_GT(pixelAt(png, v, {3.5, 3.0}).luma(), 200);  // the same x, mirrored: free
  // Free unobserved (x > 5) is white, observed (x < 5) pale blue.
  EXPECT_GT(pixelAt(png, v, {7.0, 1.0}).luma(), 245);
  const test::Pixel observed = pixelAt(png, v, {1.5, 3.0});
  EXPECT_GT(observed.b, observed.r + 10);
  EXPECT_GT(observed.luma(), 200);
  // Nodes: a waypoint is blue, a frontier orange, at their transformed positions.
  EXPECT_TRUE(near(pixelAt(png, v, m.waypoints[0]), paletteColour(0)));
  EXPECT_TRUE(near(pixelAt(png, v, m.frontiers[0]), paletteColour(1)));
  // The removed node's cross is red at its centre.
  EXPECT_TRUE(near(pixelAt(png, v, m.removed[0]), paletteColour(3), 30));
}

TEST_F(TopDownMapTest, contentOutsideTheBoundsWidensTheView) {
  TopDownMap m = corridor();
  m.frontiers.push_back({12.0, 5.0});
  const Result<MapLayout> l = layoutTopDownMap(m);
  ASSERT_TRUE(l.ok());
  EXPECT_GT(l.value().view.world.max.x, 12.0);
  EXPECT_GT(l.value().view.world.max.y, 5.0);
  EXPECT_TRUE(drawTopDownMap(m, path("outside.png")).ok());
}

TEST_F(TopDownMapTest, pointsWithoutBoundsOrRaster) {
  TopDownMap m;
  m.trajectory = {{0.0, 0.0}, {3.0, 4.0}};
  m.collisions = {{3.0, 4.0}};
  const Result<MapLayout> l = layoutTopDownMap(m);
  ASSERT_TRUE(l.ok());
  EXPECT_LT(l.value().view.world.min.x, 0.0);
  EXPECT_GT(l.value().view.world.max.y, 4.0);
  EXPECT_TRUE(drawTopDownMap(m, path("points.png")).ok());
  TopDownMap single;
  single.start = Point2{1.0, 1.0};
  EXPECT_TRUE(drawTopDownMap(single, path("single.png")).ok());
}

TEST_F(TopDownMapTest, badInputNamesTheField) {
  const std::string out = path("bad.png");
  auto errorOf = [&](const TopDownMap& m) {
    const Status st = drawTopDownMap(m, out);
    EXPECT_FALSE(st.ok());
    return st.ok() ? std::string() : st.error().describe();
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  TopDownMap mismatch = corridor();
  mismatch.raster->cells.pop_back();
  const std::string e = errorOf(mismatch);
  EXPECT_EQ(e.rfind("raster.cells: ", 0), 0U) << e;
  EXPECT_NE(e.find("3999"), std::string::npos) << e;

  TopDownMap value = corridor();
  value.raster->cells[105] = 7;
  EXPECT_NE(errorOf(value).find("raster.cells[105]"), std::string::npos);

  TopDownMap res = corridor();
  res.raster->resolution_m = 0.0;
  EXPECT_NE(errorOf(res).find("raster.resolution_m"), std::string::npos);

  TopDownMap wp = corridor();
  wp.waypoints.resize(4);
  wp.waypoints[3].y = nan;
  EXPECT_EQ(errorOf(wp), "waypoints[3].y: is NaN");

  TopDownMap edge = corridor();
  edge.edges[1].b.x = inf;
  EXPECT_EQ(errorOf(edge), "edges[1].b.x: is infinite");

  TopDownMap traj = corridor();
  traj.trajectory[2].x = nan;
  EXPECT_EQ(errorOf(traj), "trajectory[2].x: is NaN");

  TopDownMap start = corridor();
  start.start = Point2{inf, 0.0};
  EXPECT_EQ(errorOf(start), "start.x: is infinite");

  TopDownMap inverted = corridor();
  inverted.bounds = Bounds2{{10.0, 0.0}, {0.0, 4.0}};
  EXPECT_NE(errorOf(inverted).find("bounds"), std::string::npos);

  TopDownMap nothing;
  EXPECT_NE(errorOf(nothing).find("nothing to draw"), std::string::npos);

  TopDownMap small = corridor();
  small.max_long_side_px = 50;
  EXPECT_NE(errorOf(small).find("max_long_side_px"), std::string::npos);

  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(TopDownMapTest, unwritablePathIsAnErrorNamingIt) {
  const std::string out = (dir_ / "missing" / "map.png").string();
  const Status st = drawTopDownMap(corridor(), out);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().where, out);
}

RC_GTEST_PROP(MapLayout, boundsFitTheImageWithUniformScale, ()) {
  const double x0 = *rc::gen::inRange(-5000, 5000) / 10.0;
  const double y0 = *rc::gen::inRange(-5000, 5000) / 10.0;
  const double w = *rc::gen::inRange(5, 3000) / 10.0;
  const double h = *rc::gen::inRange(5, 3000) / 10.0;
  TopDownMap m;
  m.bounds = Bounds2{{x0, y0}, {x0 + w, y0 + h}};
  m.max_long_side_px = *rc::gen::inRange(400, 2000);
  m.waypoints = {{x0 + w / 2.0, y0 + h / 2.0}};
  const Result<MapLayout> l = layoutTopDownMap(m);
  RC_ASSERT(l.ok());
  const MapLayout& r = l.value();
  RC_ASSERT(std::max(r.width_px, r.height_px) <= m.max_long_side_px);
  const Point2 lo = r.view.toPixel(m.bounds->min);
  const Point2 hi = r.view.toPixel(m.bounds->max);
  RC_ASSERT(lo.x >= 0.0 && hi.x <= r.width_px && hi.y >= 0.0 && lo.y <= r.height_px);
  RC_ASSERT(hi.y < lo.y);  // y up
  RC_ASSERT(std::abs((hi.x - lo.x) / w - (lo.y - hi.y) / h) < 1e-9);
}

}  // namespace
}  // namespace omnitopo::report
