// Tests of app/report/line_plot.h: PNGs of the asked size with the series' colours; bad input names the field.
#include "omnitopo/app/report/line_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "property_tests/app/report/png_probe.h"

namespace omnitopo::report {
namespace {

using test::PngProbe;

LinePlot coveragePlot() {
  LinePlot p;
  p.title = "Coverage over time";
  p.x_label = "sim time [s]";
  p.y_label = "coverage [%]";
  p.y_range = AxisRange{0.0, 100.0};
  Series topo{"topo", {}, {}, {}, false};
  Series dense{"dense", {}, {}, {}, false};
  for (int i = 0; i <= 60; ++i) {
    const double t = 5.0 * i;
    topo.x.push_back(t);
    topo.y.push_back(100.0 * (1.0 - std::exp(-t / 60.0)));
    dense.x.push_back(t);
    dense.y.push_back(95.0 * (1.0 - std::exp(-t / 110.0)));
  }
  p.series = {topo, dense};
  return p;
}

/// Number of pixels within a small distance of colour c.
int countNear(const PngProbe& png, Rgb c) {
  int n = 0;
  for (int y = 0; y < png.height(); ++y) {
    for (int x = 0; x < png.width(); ++x) {
      const test::Pixel p = png.at(x, y);
      if (std::abs(p.r - c.r * 255) < 12 && std::abs(p.g - c.g * 255) < 12 && std::abs(p.b - c.b * 255) < 12) ++n;
    }
  }
  return n;
}

class LinePlotTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::freshTempDir("line_plot"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(LinePlotTest, writesPngOfDefaultSizeWithBothSeriesColours) {
  const std::string out = path("coverage.png");
  const Status st = plotSeries(coveragePlot(), out);
  ASSERT_TRUE(st.ok()) << st.error().describe();
  ASSERT_TRUE(test::hasPngSignature(out));
  const PngProbe png(out);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 900);
  EXPECT_EQ(png.height(), 600);
  EXPECT_GT(countNear(png, paletteColour(0)), 300);  // topo, blue
  EXPECT_GT(countNear(png, paletteColour(1)), 300);  // dense, orange
  const test::Pixel corner = png.at(2, 2);
  EXPECT_EQ(corner.luma(), 255);  // white background
}

TEST_F(LinePlotTest, sizeAndColourAreConfigurable) {
  LinePlot p = coveragePlot();
  p.width_px = 640;
  p.height_px = 420;
  p.series[0].colour = Rgb{0.0, 0.8, 0.0};
  p.series[1].dashed = true;
  const std::string out = path("small.png");
  ASSERT_TRUE(plotSeries(p, out).ok());
  const PngProbe png(out);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 640);
  EXPECT_EQ(png.height(), 420);
  EXPECT_GT(countNear(png, {0.0, 0.8, 0.0}), 200);
  EXPECT_LT(countNear(png, paletteColour(0)), 20);
}

TEST_F(LinePlotTest, flatAndSinglePointSeriesDraw) {
  LinePlot p;
  p.x_label = "t [s]";
  p.y_label = "volume [m³]";
  p.series = {{"flat", {0.0, 1.0, 2.0}, {3.0, 3.0, 3.0}, {}, false}, {"one", {1.0}, {2.0}, {}, false}};
  EXPECT_TRUE(plotSeries(p, path("flat.png")).ok());
}

TEST_F(LinePlotTest, panelsSitSideBySide) {
  LinePlot volume = coveragePlot();
  volume.y_range.reset();
  volume.y_label = "explored volume [m³]";
  volume.width_px = 700;
  const std::string out = path("panels.png");
  ASSERT_TRUE(plotPanels({coveragePlot(), volume}, out).ok());
  const PngProbe png(out);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 1600);
  EXPECT_EQ(png.height(), 600);
}

TEST_F(LinePlotTest, badInputNamesTheField) {
  const std::string out = path("bad.png");
  auto errorOf = [&](const LinePlot& p) {
    const Status st = plotSeries(p, out);
    EXPECT_FALSE(st.ok());
    return st.ok() ? std::string() : st.error().describe();
  };
  LinePlot none = coveragePlot();
  none.series.clear();
  EXPECT_NE(errorOf(none).find("series"), std::string::npos);

  LinePlot empty = coveragePlot();
  empty.series[1].x.clear();
  empty.series[1].y.clear();
  EXPECT_NE(errorOf(empty).find("series[1] 'dense'"), std::string::npos);

  LinePlot mismatch = coveragePlot();
  mismatch.series[0].y.pop_back();
  const std::string m = errorOf(mismatch);
  EXPECT_NE(m.find("series[0] 'topo'"), std::string::npos) << m;
  EXPECT_NE(m.find("61"), std::string::npos) << m;

  LinePlot nan = coveragePlot();
  nan.series[1].y[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(errorOf(nan), "series[1] 'dense'.y[7]: is NaN");

  LinePlot inf = coveragePlot();
  inf.series[0].x[3] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(errorOf(inf), "series[0] 'topo'.x[3]: is infinite");

  LinePlot nameless = coveragePlot();
  nameless.series[0].name.clear();
  EXPECT_NE(errorOf(nameless).find(".name"), std::string::npos);

  LinePlot inverted = coveragePlot();
  inverted.y_range = AxisRange{100.0, 0.0};
  EXPECT_NE(errorOf(inverted).find("y_range"), std::string::npos);

  LinePlot tiny = coveragePlot();
  tiny.width_px = 10;
  EXPECT_NE(errorOf(tiny).find("width_px"), std::string::npos);

  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(LinePlotTest, unwritablePathIsAnErrorNamingIt) {
  const std::string out = (dir_ / "no_such_folder" / "coverage.png").string();
  const Status st = plotSeries(coveragePlot(), out);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().where, out);
  const Status empty = plotSeries(coveragePlot(), "");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().where, "png_path");
}

TEST_F(LinePlotTest, panelErrorsNameThePanel) {
  LinePlot bad = coveragePlot();
  bad.series[0].y[0] = std::numeric_limits<double>::quiet_NaN();
  const Status st = plotPanels({coveragePlot(), bad}, path("p.png"));
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().where, "panels[1].series[0] 'topo'.y[0]");
  EXPECT_FALSE(plotPanels({}, path("p.png")).ok());
}

}  // namespace
}  // namespace omnitopo::report
