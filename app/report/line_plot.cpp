#include "omnitopo/app/report/line_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "omnitopo/app/report/canvas.h"

namespace omnitopo::report {
namespace {

using detail::Canvas;
using detail::crisp;
using detail::HAlign;
using detail::VAlign;

constexpr Rgb kInk{0.15, 0.15, 0.15};
constexpr Rgb kFrame{0.35, 0.35, 0.35};
constexpr Rgb kGrid{0.90, 0.90, 0.90};
constexpr int kMinSide = 200;
constexpr int kMaxSide = 10000;

std::string seriesName(const Series& s, std::size_t i) { return "series[" + std::to_string(i) + "] '" + s.name + "'"; }

Status checkRange(const std::optional<AxisRange>& r, const char* field) {
  if (!r) return Ok{};
  if (!std::isfinite(r->min) || !std::isfinite(r->max)) return Error{"min and max must be finite", field};
  if (!(r->min < r->max)) {
    return Error{"min (" + std::to_string(r->min) + ") must be below max (" + std::to_string(r->max) + ")", field};
  }
  return Ok{};
}

Status checkValues(const std::vector<double>& v, const std::string& where) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k])) {
      return Error{std::isnan(v[k]) ? "is NaN" : "is infinite", where + "[" + std::to_string(k) + "]"};
    }
  }
  return Ok{};
}

/// Data range of one coordinate over all series.
AxisRange dataRange(const LinePlot& plot, bool x_axis) {
  AxisRange r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Series& s : plot.series) {
    for (const double v : x_axis ? s.x : s.y) {
      r.min = std::min(r.min, v);
      r.max = std::max(r.max, v);
    }
  }
  return r;
}

/// Pixel rectangle.
struct Box {
  double left = 0.0;
  double top = 0.0;
  double right = 0.0;
  double bottom = 0.0;
  bool contains(double x, double y) const { return x >= left && x <= right && y >= top && y <= bottom; }
};

/// Maps data to pixels inside the frame.
struct Axes {
  Box frame;
  AxisRange x;
  AxisRange y;
  double px(double v) const { return frame.left + (v - x.min) / (x.max - x.min) * (frame.right - frame.left); }
  double py(double v) const { return frame.bottom - (v - y.min) / (y.max - y.min) * (frame.bottom - frame.top); }
};

Rgb colourOf(const LinePlot& plot, std::size_t i) { return plot.series[i].colour.value_or(paletteColour(i)); }

void strokeSeries(const Canvas& c, const Axes& a, const Series& s, Rgb colour) {
  cairo_t* cr = c.cr();
  c.colour(colour);
  cairo_set_line_width(cr, 2.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  const std::array<double, 2> dash{7.0, 4.0};
  cairo_set_dash(cr, dash.data(), s.dashed ? 2 : 0, 0.0);
  if (s.x.size() == 1) {
    cairo_arc(cr, a.px(s.x[0]), a.py(s.y[0]), 3.5, 0.0, 2.0 * std::numbers::pi);
    cairo_fill(cr);
    return;
  }
  cairo_move_to(cr, a.px(s.x[0]), a.py(s.y[0]));
  for (std::size_t k = 1; k < s.x.size(); ++k) cairo_line_to(cr, a.px(s.x[k]), a.py(s.y[k]));
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

/// How many points of the curves, sampled every few pixels, fall inside box.
int curveHits(const LinePlot& plot, const Axes& a, const Box& box) {
  int hits = 0;
  for (const Series& s : plot.series) {
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      const double x1 = a.px(s.x[k]);
      const double y1 = a.py(s.y[k]);
      const double x0 = k == 0 ? x1 : a.px(s.x[k - 1]);
      const double y0 = k == 0 ? y1 : a.py(s.y[k - 1]);
      const int steps = std::clamp(static_cast<int>(std::hypot(x1 - x0, y1 - y0) / 4.0), 1, 2000);
      for (int j = 0; j < steps; ++j) {
        const double t = (j + 1.0) / steps;
        if (box.contains(x0 + t * (x1 - x0), y0 + t * (y1 - y0))) ++hits;
      }
    }
  }
  return hits;
}

void drawLegend(const Canvas& c, const LinePlot& plot, const Axes& a) {
  if (plot.legend == LegendPlace::Hidden) return;
  cairo_t* cr = c.cr();
  c.font(13.0);
  constexpr double kPad = 8.0, kRow = 20.0, kSample = 26.0, kGap = 7.0, kInset = 10.0;
  double text_w = 0.0;
  for (const Series& s : plot.series) text_w = std::max(text_w, c.textWidth(s.name));
  const double w = kPad + kSample + kGap + text_w + kPad;
  const double h = kPad + kRow * static_cast<double>(plot.series.size()) + kPad - 4.0;
  const Box f = a.frame;
  const std::array<Box, 4> corners{{
      {f.left + kInset, f.top + kInset, f.left + kInset + w, f.top + kInset + h},          // top left
      {f.right - kInset - w, f.top + kInset, f.right - kInset, f.top + kInset + h},        // top right
      {f.left + kInset, f.bottom - kInset - h, f.left + kInset + w, f.bottom - kInset},    // bottom left
      {f.right - kInset - w, f.bottom - kInset - h, f.right - kInset, f.bottom - kInset},  // bottom right
  }};
  std::size_t pick = 0;
  switch (plot.legend) {
    case LegendPlace::TopLeft: pick = 0; break;
    case LegendPlace::TopRight: pick = 1; break;
    case LegendPlace::BottomLeft: pick = 2; break;
    case LegendPlace::BottomRight: pick = 3; break;
    default: {
      // Prefer bottom right, then top left, on ties: where rising and falling curves usually leave room.
      int best = std::numeric_limits<int>::max();
      for (const std::size_t i : {3U, 0U, 1U, 2U}) {
        const int hits = curveHits(plot, a, corners[i]);
        if (hits < best) {
          best = hits;
          pick = i;
        }
      }
    }
  }
  const Box b = corners[pick];
  cairo_rectangle(cr, std::round(b.left) + 0.5, std::round(b.top) + 0.5, std::round(w), std::round(h));
  c.colour({1.0, 1.0, 1.0}, 0.92);
  cairo_fill_preserve(cr);
  c.colour({0.8, 0.8, 0.8});
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const double y = b.top + kPad + kRow * (static_cast<double>(i) + 0.5) - 2.0;
    const Series& s = plot.series[i];
    Series sample{s.name, {0.0, 1.0}, {0.0, 0.0}, s.colour, s.dashed};
    const Axes unit{{b.left + kPad, y, b.left + kPad + kSample, y}, {0.0, 1.0}, {-1.0, 1.0}};
    strokeSeries(c, unit, sample, colourOf(plot, i));
    c.colour(kInk);
    c.text(s.name, b.left + kPad + kSample + kGap, y, HAlign::Left, VAlign::Middle);
  }
}

void drawPanel(const Canvas& c, const LinePlot& plot, double x0, double y0) {
  cairo_t* cr = c.cr();
  const double w = plot.width_px;
  const double h = plot.height_px;
  const double top = y0 + (plot.title.empty() ? 20.0 : 52.0);
  const Box frame{std::round(x0 + 84.0), std::round(top), std::round(x0 + w - 28.0), std::round(y0 + h - 64.0)};

  AxisRange xr = dataRange(plot, true);
  AxisRange yr = dataRange(plot, false);
  if (plot.y_from_zero) yr = {std::min(yr.min, 0.0), std::max(yr.max, 0.0)};
  const int x_target = std::max(2, static_cast<int>((frame.right - frame.left) / 110.0));
  const int y_target = std::max(2, static_cast<int>((frame.bottom - frame.top) / 70.0));
  xr = plot.x_range.value_or(niceRange(xr, x_target));
  yr = plot.y_range.value_or(niceRange(yr, y_target));
  const Axes a{frame, xr, yr};

  if (!plot.title.empty()) {
    c.colour(kInk);
    c.font(18.0, true);
    c.text(plot.title, (frame.left + frame.right) / 2.0, y0 + 30.0, HAlign::Centre, VAlign::Baseline);
  }

  // Grid and ticks.
  const double x_step = niceStep(xr.max - xr.min, x_target);
  const double y_step = niceStep(yr.max - yr.min, y_target);
  const std::vector<double> xt = niceTicks(xr, x_target);
  const std::vector<double> yt = niceTicks(yr, y_target);
  cairo_set_line_width(cr, 1.0);
  c.colour(kGrid);
  for (const double v : xt) {
    cairo_move_to(cr, crisp(a.px(v)), frame.top);
    cairo_line_to(cr, crisp(a.px(v)), frame.bottom);
  }
  for (const double v : yt) {
    cairo_move_to(cr, frame.left, crisp(a.py(v)));
    cairo_line_to(cr, frame.right, crisp(a.py(v)));
  }
  cairo_stroke(cr);
  c.colour(kFrame);
  c.font(13.0);
  for (const double v : xt) {
    cairo_move_to(cr, crisp(a.px(v)), frame.bottom);
    cairo_line_to(cr, crisp(a.px(v)), frame.bottom + 5.0);
  }
  for (const double v : yt) {
    cairo_move_to(cr, frame.left, crisp(a.py(v)));
    cairo_line_to(cr, frame.left - 5.0, crisp(a.py(v)));
  }
  cairo_stroke(cr);
  c.colour(kInk);
  double widest_y_label = 0.0;
  for (const double v : xt) c.text(formatTick(v, x_step), a.px(v), frame.bottom + 10.0, HAlign::Centre, VAlign::Top);
  for (const double v : yt) {
    const std::string label = formatTick(v, y_step);
    widest_y_label = std::max(widest_y_label, c.textWidth(label));
    c.text(label, frame.left - 9.0, a.py(v), HAlign::Right, VAlign::Middle);
  }
  c.font(14.0);
  c.text(plot.x_label, (frame.left + frame.right) / 2.0, frame.bottom + 46.0, HAlign::Centre, VAlign::Baseline);
  const double y_label_x = std::max(x0 + 20.0, frame.left - 9.0 - widest_y_label - 12.0);
  c.text(plot.y_label, y_label_x, (frame.top + frame.bottom) / 2.0, HAlign::Centre, VAlign::Baseline,
         std::numbers::pi / 2.0);

  // Curves, clipped to the frame.
  cairo_save(cr);
  cairo_rectangle(cr, frame.left, frame.top, frame.right - frame.left, frame.bottom - frame.top);
  cairo_clip(cr);
  for (std::size_t i = 0; i < plot.series.size(); ++i) strokeSeries(c, a, plot.series[i], colourOf(plot, i));
  cairo_restore(cr);

  c.colour(kFrame);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, frame.left + 0.5, frame.top + 0.5, frame.right - frame.left, frame.bottom - frame.top);
  cairo_stroke(cr);
  drawLegend(c, plot, a);
}

}  // namespace

Status validate(const LinePlot& plot) {
  if (plot.width_px < kMinSide || plot.width_px > kMaxSide || plot.height_px < kMinSide || plot.height_px > kMaxSide) {
    return Error{std::to_string(plot.width_px) + " x " + std::to_string(plot.height_px) +
                     " px is outside 200..10000 px per side",
                 "width_px/height_px"};
  }
  if (plot.series.empty()) return Error{"the plot has no series", "series"};
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    const std::string where = seriesName(s, i);
    if (s.name.empty()) return Error{"the name (legend entry) is empty", where + ".name"};
    if (s.x.empty() && s.y.empty()) return Error{"has no samples", where};
    if (s.x.size() != s.y.size()) {
      return Error{"x has " + std::to_string(s.x.size()) + " samples but y has " + std::to_string(s.y.size()), where};
    }
    if (Status st = checkValues(s.x, where + ".x"); !st) return st;
    if (Status st = checkValues(s.y, where + ".y"); !st) return st;
    if (s.colour && !(s.colour->r >= 0.0 && s.colour->r <= 1.0 && s.colour->g >= 0.0 && s.colour->g <= 1.0 &&
                      s.colour->b >= 0.0 && s.colour->b <= 1.0)) {
      return Error{"channels must be in 0..1", where + ".colour"};
    }
  }
  if (Status st = checkRange(plot.x_range, "x_range"); !st) return st;
  return checkRange(plot.y_range, "y_range");
}

Status plotSeries(const LinePlot& plot, const std::string& png_path) { return plotPanels({plot}, png_path); }

Status plotPanels(const std::vector<LinePlot>& panels, const std::string& png_path) {
  if (panels.empty()) return Error{"no panels to draw", "panels"};
  int width = 0;
  int height = 0;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    if (Status st = validate(panels[i]); !st) {
      if (panels.size() == 1) return st;
      return Error{st.error().message, "panels[" + std::to_string(i) + "]." + st.error().where};
    }
    width += panels[i].width_px;
    height = std::max(height, panels[i].height_px);
  }
  if (width > kMaxSide)
    return Error{"the panels are " + std::to_string(width) + " px wide in all, over 10000", "panels"};
  const Canvas canvas(width, height);
  if (Status st = canvas.status(); !st) return st;
  double x0 = 0.0;
  for (const LinePlot& p : panels) {
    drawPanel(canvas, p, x0, 0.0);
    x0 += p.width_px;
  }
  return canvas.writePng(png_path);
}

}  // namespace omnitopo::report
