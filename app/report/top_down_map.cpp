#include "omnitopo/app/report/top_down_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>

#include "omnitopo/app/report/canvas.h"
#include "omnitopo/app/report/colour.h"
#include "omnitopo/app/report/ticks.h"

namespace omnitopo::report {
namespace {

using detail::Canvas;
using detail::crisp;
using detail::HAlign;
using detail::VAlign;

constexpr Rgb kInk{0.15, 0.15, 0.15};
constexpr Rgb kFrame{0.35, 0.35, 0.35};
constexpr Rgb kOccupied{0.33, 0.34, 0.36};
constexpr Rgb kFree{1.0, 1.0, 1.0};
constexpr Rgb kUnknown{0.86, 0.86, 0.86};
constexpr Rgb kObserved{0.84, 0.91, 0.96};
constexpr Rgb kEdge{0.55, 0.62, 0.70};
constexpr Rgb kTrajectory{0x94 / 255.0, 0x67 / 255.0, 0xbd / 255.0};
constexpr Rgb kWaypoint{0x1f / 255.0, 0x77 / 255.0, 0xb4 / 255.0};
constexpr Rgb kFrontier{0xff / 255.0, 0x7f / 255.0, 0x0e / 255.0};
constexpr Rgb kRemoved{0xd6 / 255.0, 0x27 / 255.0, 0x28 / 255.0};
constexpr Rgb kCollision{0.85, 0.0, 0.0};
constexpr Rgb kStart{0.0, 0.0, 0.0};

constexpr double kMarginLeft = 70.0;
constexpr double kMarginRight = 24.0;
constexpr double kMarginTopTitle = 48.0;
constexpr double kMarginTopBare = 18.0;
constexpr double kAxisBelow = 56.0;  // tick labels and the x label under the frame
constexpr double kLegendRow = 22.0;
constexpr double kLegendFont = 13.0;
constexpr double kMinWidth = 560.0;  // room for the legend and title of a narrow map

Status checkPoint(Point2 p, const std::string& where) {
  if (!std::isfinite(p.x)) return Error{std::isnan(p.x) ? "is NaN" : "is infinite", where + ".x"};
  if (!std::isfinite(p.y)) return Error{std::isnan(p.y) ? "is NaN" : "is infinite", where + ".y"};
  return Ok{};
}

Status checkPoints(const std::vector<Point2>& points, const std::string& field) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (Status st = checkPoint(points[i], field + "[" + std::to_string(i) + "]"); !st) return st;
  }
  return Ok{};
}

Status checkRaster(const OccupancySlice& r) {
  if (Status st = checkPoint(r.origin, "raster.origin"); !st) return st;
  if (!std::isfinite(r.resolution_m) || r.resolution_m <= 0.0) {
    return Error{"must be finite and > 0, not " + std::to_string(r.resolution_m), "raster.resolution_m"};
  }
  if (r.width < 1 || r.width > 32767 || r.height < 1 || r.height > 32767) {
    return Error{std::to_string(r.width) + " x " + std::to_string(r.height) + " cells is outside 1..32767 per side",
                 "raster.width/height"};
  }
  const std::size_t expected = static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height);
  if (r.cells.size() != expected) {
    return Error{"has " + std::to_string(r.cells.size()) + " values but width * height = " + std::to_string(r.width) +
                     " * " + std::to_string(r.height) + " = " + std::to_string(expected),
                 "raster.cells"};
  }
  for (std::size_t k = 0; k < r.cells.size(); ++k) {
    if (r.cells[k] > cell::kObserved) {
      return Error{"value " + std::to_string(r.cells[k]) + " at (ix " + std::to_string(k % r.width) + ", iy " +
                       std::to_string(k / r.width) + ") is not one of cell:: 0..3",
                   "raster.cells[" + std::to_string(k) + "]"};
    }
  }
  const Point2 far{r.origin.x + r.width * r.resolution_m, r.origin.y + r.height * r.resolution_m};
  return checkPoint(far, "raster extent");
}

/// Grows b to hold p.
void include(Bounds2& b, Point2 p) {
  b.min.x = std::min(b.min.x, p.x);
  b.min.y = std::min(b.min.y, p.y);
  b.max.x = std::max(b.max.x, p.x);
  b.max.y = std::max(b.max.y, p.y);
}

/// Calls f on every drawn point.
void forEachPoint(const TopDownMap& m, const std::function<void(Point2)>& f) {
  for (const auto* list : {&m.trajectory, &m.waypoints, &m.frontiers, &m.removed, &m.collisions}) {
    for (const Point2 p : *list) f(p);
  }
  for (const Segment2& e : m.edges) {
    f(e.a);
    f(e.b);
  }
  if (m.start) f(*m.start);
}

/// The world rectangle to show: the bounds (or the raster), grown to hold everything drawn so nothing is hidden.
Bounds2 worldView(const TopDownMap& m, bool& content_outside_bounds) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Bounds2 content{{kInf, kInf}, {-kInf, -kInf}};
  forEachPoint(m, [&](Point2 p) { include(content, p); });
  Bounds2 v = content;
  if (m.raster) {
    const OccupancySlice& r = *m.raster;
    include(v, r.origin);
    include(v, {r.origin.x + r.width * r.resolution_m, r.origin.y + r.height * r.resolution_m});
  }
  content_outside_bounds = false;
  if (m.bounds) {
    const Bounds2& b = *m.bounds;
    content_outside_bounds =
        content.min.x < b.min.x || content.min.y < b.min.y || content.max.x > b.max.x || content.max.y > b.max.y;
    if (!content_outside_bounds) return b;
    include(v, b.min);
    include(v, b.max);
  }
  // No bounds, or content outside them: pad so markers on the edge stay inside the frame.
  const double pad = std::max({0.03 * (v.max.x - v.min.x), 0.03 * (v.max.y - v.min.y), 0.5});
  return {{v.min.x - pad, v.min.y - pad}, {v.max.x + pad, v.max.y + pad}};
}

/// A legend entry: a symbol drawn by kind and its text.
enum class Symbol {
  Occupied,
  Free,
  Observed,
  Unknown,
  Trajectory,
  Edge,
  Waypoint,
  Frontier,
  Start,
  Removed,
  Collision
};
struct LegendEntry {
  Symbol symbol;
  std::string text;
};

double pathLength(const std::vector<Point2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    length += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return length;
}

std::vector<LegendEntry> legendEntries(const TopDownMap& m) {
  std::vector<LegendEntry> out;
  auto count = [](const char* what, std::size_t n) { return std::string(what) + " (" + std::to_string(n) + ")"; };
  if (m.raster) {
    const auto& c = m.raster->cells;
    if (std::find(c.begin(), c.end(), cell::kOccupied) != c.end()) out.push_back({Symbol::Occupied, "obstacles"});
    if (std::find(c.begin(), c.end(), cell::kObserved) != c.end()) out.push_back({Symbol::Observed, "observed"});
    if (std::find(c.begin(), c.end(), cell::kUnknown) != c.end()) {
      // White needs no key on a ground-truth map, but does next to unknown grey.
      if (std::find(c.begin(), c.end(), cell::kFree) != c.end()) out.push_back({Symbol::Free, "free"});
      out.push_back({Symbol::Unknown, "unknown"});
    }
  }
  if (m.trajectory.size() >= 2) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "trajectory (%.1f m)", pathLength(m.trajectory));
    out.push_back({Symbol::Trajectory, buf});
  }
  if (!m.edges.empty()) out.push_back({Symbol::Edge, count("edges", m.edges.size())});
  if (!m.waypoints.empty()) out.push_back({Symbol::Waypoint, count("waypoints", m.waypoints.size())});
  if (!m.frontiers.empty()) out.push_back({Symbol::Frontier, count("frontiers", m.frontiers.size())});
  if (m.start) out.push_back({Symbol::Start, "start"});
  if (!m.removed.empty()) out.push_back({Symbol::Removed, count("removed", m.removed.size())});
  if (!m.collisions.empty()) out.push_back({Symbol::Collision, count("collisions", m.collisions.size())});
  return out;
}

constexpr double kSymbolWidth = 22.0;
constexpr double kSymbolGap = 6.0;
constexpr double kEntryGap = 22.0;

double entryWidth(const Canvas& c, const LegendEntry& e) { return kSymbolWidth + kSymbolGap + c.textWidth(e.text); }

/// Rows of legend entries (indices) that fit in width.
std::vector<std::vector<std::size_t>> legendRows(const Canvas& c, const std::vector<LegendEntry>& entries,
                                                 double width) {
  c.font(kLegendFont);
  std::vector<std::vector<std::size_t>> rows;
  double used = 0.0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double w = entryWidth(c, entries[i]);
    if (rows.empty() || used + kEntryGap + w > width) {
      rows.push_back({i});
      used = w;
    } else {
      rows.back().push_back(i);
      used += kEntryGap + w;
    }
  }
  return rows;
}

struct FullLayout {
  MapLayout layout;
  std::vector<LegendEntry> legend;
  std::vector<std::vector<std::size_t>> rows;
  bool dashed_bounds = false;
};

Result<FullLayout> computeLayout(const TopDownMap& m) {
  if (Status st = validate(m); !st) return st.error();
  FullLayout out;
  const Bounds2 w = worldView(m, out.dashed_bounds);
  const double w_m = w.max.x - w.min.x;
  const double h_m = w.max.y - w.min.y;
  out.legend = legendEntries(m);
  const Canvas measure(1, 1);
  const double top = m.title.empty() ? kMarginTopBare : kMarginTopTitle;
  const double max_side = m.max_long_side_px;
  std::size_t n_rows = out.legend.empty() ? 0 : 1;
  double scale = 0.0;
  double width = 0.0;
  double bottom = 0.0;
  // The legend's row count depends on the width, which depends on the scale: iterate to a fixed point.
  for (int iter = 0; iter < 6; ++iter) {
    bottom = kAxisBelow + (n_rows == 0 ? 0.0 : 8.0 + kLegendRow * static_cast<double>(n_rows));
    scale = std::min((max_side - kMarginLeft - kMarginRight) / w_m, (max_side - top - bottom) / h_m);
    width = std::max(std::min(kMinWidth, max_side), std::floor(kMarginLeft + kMarginRight + scale * w_m));
    out.rows = legendRows(measure, out.legend, width - 20.0);
    if (out.rows.size() <= n_rows) break;
    n_rows = out.rows.size();
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    return Error{"max_long_side_px = " + std::to_string(m.max_long_side_px) + " leaves no room for the map",
                 "max_long_side_px"};
  }
  const double map_w = scale * w_m;
  const double map_h = scale * h_m;
  MapLayout& l = out.layout;
  l.width_px = static_cast<int>(width);
  l.height_px = static_cast<int>(std::ceil(top + map_h + bottom - 1e-6));
  // A narrow map is centred under the title; otherwise it starts after the y axis labels.
  const double left = std::max(kMarginLeft, std::floor((width - map_w) / 2.0 + (kMarginLeft - kMarginRight) / 2.0));
  l.view = MapView{w, scale, left, top};
  return out;
}

void drawSymbol(const Canvas& c, Symbol s, double x, double y, double size) {
  cairo_t* cr = c.cr();
  cairo_new_path(cr);
  switch (s) {
    case Symbol::Occupied:
    case Symbol::Free:
    case Symbol::Observed:
    case Symbol::Unknown: {
      const Rgb fill = s == Symbol::Occupied   ? kOccupied
                       : s == Symbol::Free     ? kFree
                       : s == Symbol::Observed ? kObserved
                                               : kUnknown;
      cairo_rectangle(cr, x - 7.0, y - 6.0, 14.0, 12.0);
      c.colour(fill);
      cairo_fill_preserve(cr);
      c.colour({0.6, 0.6, 0.6});
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
      break;
    }
    case Symbol::Trajectory:
    case Symbol::Edge:
      c.colour(s == Symbol::Trajectory ? kTrajectory : kEdge);
      cairo_set_line_width(cr, s == Symbol::Trajectory ? 2.0 : 1.2);
      cairo_move_to(cr, x - 10.0, y);
      cairo_line_to(cr, x + 10.0, y);
      cairo_stroke(cr);
      break;
    case Symbol::Waypoint:
    case Symbol::Frontier: {
      const double r = s == Symbol::Waypoint ? std::max(size * 0.8, 3.2) : std::max(size, 4.5);
      cairo_arc(cr, x, y, r, 0.0, 2.0 * std::numbers::pi);
      c.colour(s == Symbol::Waypoint ? kWaypoint : kFrontier);
      cairo_fill_preserve(cr);
      c.colour({1.0, 1.0, 1.0});
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
      break;
    }
    case Symbol::Start: {
      const double r = std::max(size * 1.8, 7.0);
      cairo_move_to(cr, x, y - r);
      cairo_line_to(cr, x + r * 0.87, y + r * 0.5);
      cairo_line_to(cr, x - r * 0.87, y + r * 0.5);
      cairo_close_path(cr);
      c.colour(kStart);
      cairo_fill_preserve(cr);
      c.colour({1.0, 1.0, 1.0});
      cairo_set_line_width(cr, 1.2);
      cairo_stroke(cr);
      break;
    }
    case Symbol::Removed: {
      const double r = std::max(size, 4.5);
      c.colour(kRemoved);
      cairo_set_line_width(cr, 2.0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_move_to(cr, x - r, y - r);
      cairo_line_to(cr, x + r, y + r);
      cairo_move_to(cr, x - r, y + r);
      cairo_line_to(cr, x + r, y - r);
      cairo_stroke(cr);
      break;
    }
    case Symbol::Collision: {
      const double r = size * 1.9;
      c.colour(kCollision);
      cairo_set_line_width(cr, 2.5);
      cairo_arc(cr, x, y, r, 0.0, 2.0 * std::numbers::pi);
      cairo_stroke(cr);
      cairo_set_line_width(cr, 2.0);
      cairo_move_to(cr, x - r * 0.55, y - r * 0.55);
      cairo_line_to(cr, x + r * 0.55, y + r * 0.55);
      cairo_move_to(cr, x - r * 0.55, y + r * 0.55);
      cairo_line_to(cr, x + r * 0.55, y - r * 0.55);
      cairo_stroke(cr);
      break;
    }
  }
}

std::uint32_t argb(Rgb c) {
  auto channel = [](double v) { return static_cast<std::uint32_t>(std::lround(v * 255.0)); };
  return 0xff000000U | channel(c.r) << 16U | channel(c.g) << 8U | channel(c.b);
}

Status drawRaster(const Canvas& c, const MapView& v, const OccupancySlice& r) {
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, r.width, r.height);
  if (const cairo_status_t st = cairo_surface_status(img); st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(img);
    return Error{std::string("cairo cannot hold the raster: ") + cairo_status_to_string(st), "raster"};
  }
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  const std::uint32_t colours[4] = {argb(kFree), argb(kOccupied), argb(kUnknown), argb(kObserved)};
  for (int iy = 0; iy < r.height; ++iy) {
    // Image rows run downwards, world rows upwards.
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(r.height - 1 - iy) * stride);
    for (int ix = 0; ix < r.width; ++ix) row[ix] = colours[r.cells[static_cast<std::size_t>(iy) * r.width + ix]];
  }
  cairo_surface_mark_dirty(img);
  cairo_t* cr = c.cr();
  cairo_save(cr);
  const Point2 corner = v.toPixel({r.origin.x, r.origin.y + r.height * r.resolution_m});
  const double cell_px = v.px_per_m * r.resolution_m;
  cairo_translate(cr, corner.x, corner.y);
  cairo_scale(cr, cell_px, cell_px);
  cairo_set_source_surface(cr, img, 0.0, 0.0);
  // Enlarged cells stay crisp blocks; shrunk ones are averaged so that thin walls do not vanish.
  cairo_pattern_set_filter(cairo_get_source(cr), cell_px >= 2.0 ? CAIRO_FILTER_NEAREST : CAIRO_FILTER_GOOD);
  cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);
  cairo_rectangle(cr, 0.0, 0.0, r.width, r.height);
  cairo_fill(cr);
  cairo_restore(cr);
  cairo_surface_destroy(img);
  return Ok{};
}

void drawAxes(const Canvas& c, const MapView& v, double frame_w, double frame_h) {
  cairo_t* cr = c.cr();
  const double left = v.left_px;
  const double top = v.top_px;
  const double right = left + frame_w;
  const double bottom = top + frame_h;
  const AxisRange xr{v.world.min.x, v.world.max.x};
  const AxisRange yr{v.world.min.y, v.world.max.y};
  const int x_target = std::max(3, static_cast<int>(frame_w / 100.0));
  const int y_target = std::max(3, static_cast<int>(frame_h / 80.0));
  const double x_step = niceStep(xr.max - xr.min, x_target);
  const double y_step = niceStep(yr.max - yr.min, y_target);
  c.colour(kFrame);
  cairo_set_line_width(cr, 1.0);
  // Right and bottom edges are at fractional pixels in general: the frame hugs the map exactly, not a rounding.
  cairo_rectangle(cr, left - 0.5, top - 0.5, frame_w + 1.0, frame_h + 1.0);
  cairo_stroke(cr);
  c.font(12.0);
  for (const double t : niceTicks(xr, x_target)) {
    const double px = crisp(v.toPixel({t, 0.0}).x);
    c.colour(kFrame);
    cairo_move_to(cr, px, bottom);
    cairo_line_to(cr, px, bottom + 5.0);
    cairo_stroke(cr);
    c.colour(kInk);
    c.text(formatTick(t, x_step), px, bottom + 9.0, HAlign::Centre, VAlign::Top);
  }
  double widest = 0.0;
  for (const double t : niceTicks(yr, y_target)) {
    const double py = crisp(v.toPixel({0.0, t}).y);
    c.colour(kFrame);
    cairo_move_to(cr, left, py);
    cairo_line_to(cr, left - 5.0, py);
    cairo_stroke(cr);
    c.colour(kInk);
    const std::string label = formatTick(t, y_step);
    widest = std::max(widest, c.textWidth(label));
    c.text(label, left - 8.0, py, HAlign::Right, VAlign::Middle);
  }
  c.font(13.0);
  c.text("x [m]", (left + right) / 2.0, bottom + 40.0, HAlign::Centre, VAlign::Baseline);
  c.text("y [m]", left - 8.0 - widest - 10.0, (top + bottom) / 2.0, HAlign::Centre, VAlign::Baseline,
         std::numbers::pi / 2.0);
}

}  // namespace

Point2 MapView::toPixel(Point2 p_W) const {
  return {left_px + (p_W.x - world.min.x) * px_per_m, top_px + (world.max.y - p_W.y) * px_per_m};
}

Status validate(const TopDownMap& m) {
  if (m.max_long_side_px < 300 || m.max_long_side_px > 10000) {
    return Error{std::to_string(m.max_long_side_px) + " is outside 300..10000", "max_long_side_px"};
  }
  if (m.bounds) {
    if (Status st = checkPoint(m.bounds->min, "bounds.min"); !st) return st;
    if (Status st = checkPoint(m.bounds->max, "bounds.max"); !st) return st;
    if (!(m.bounds->min.x < m.bounds->max.x) || !(m.bounds->min.y < m.bounds->max.y)) {
      return Error{"min must be below max in x and in y", "bounds"};
    }
  }
  if (m.raster) {
    if (Status st = checkRaster(*m.raster); !st) return st;
  }
  if (Status st = checkPoints(m.trajectory, "trajectory"); !st) return st;
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    const std::string where = "edges[" + std::to_string(i) + "]";
    if (Status st = checkPoint(m.edges[i].a, where + ".a"); !st) return st;
    if (Status st = checkPoint(m.edges[i].b, where + ".b"); !st) return st;
  }
  if (Status st = checkPoints(m.waypoints, "waypoints"); !st) return st;
  if (Status st = checkPoints(m.frontiers, "frontiers"); !st) return st;
  if (m.start) {
    if (Status st = checkPoint(*m.start, "start"); !st) return st;
  }
  if (Status st = checkPoints(m.removed, "removed"); !st) return st;
  if (Status st = checkPoints(m.collisions, "collisions"); !st) return st;
  if (!m.bounds && !m.raster) {
    bool any = false;
    forEachPoint(m, [&](Point2) { any = true; });
    if (!any) return Error{"nothing to draw: no bounds, raster or points", "map"};
  }
  return Ok{};
}

Result<MapLayout> layoutTopDownMap(const TopDownMap& map) {
  Result<FullLayout> full = computeLayout(map);
  if (!full) return full.error();
  return full.value().layout;
}

Status drawTopDownMap(const TopDownMap& m, const std::string& png_path) {
  Result<FullLayout> full = computeLayout(m);
  if (!full) return full.error();
  const FullLayout& f = full.value();
  const MapView& v = f.layout.view;
  const Canvas c(f.layout.width_px, f.layout.height_px);
  if (Status st = c.status(); !st) return st;
  cairo_t* cr = c.cr();
  const double frame_w = (v.world.max.x - v.world.min.x) * v.px_per_m;
  const double frame_h = (v.world.max.y - v.world.min.y) * v.px_per_m;

  cairo_save(cr);
  cairo_rectangle(cr, v.left_px, v.top_px, frame_w, frame_h);
  cairo_clip(cr);
  if (m.raster) {
    if (Status st = drawRaster(c, v, *m.raster); !st) return st;
  }
  if (f.dashed_bounds && m.bounds) {
    const Point2 a = v.toPixel({m.bounds->min.x, m.bounds->max.y});
    const Point2 b = v.toPixel({m.bounds->max.x, m.bounds->min.y});
    const double dash[2] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    c.colour(kFrame);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, a.x, a.y, b.x - a.x, b.y - a.y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  cairo_restore(cr);

  // Marker size follows the scale a little, so a 10 m corridor does not get pin-pricks and a tunnel no blobs.
  const double marker = std::clamp(0.12 * v.px_per_m, 3.0, 6.0);
  c.colour(kEdge);
  cairo_set_line_width(cr, 1.2);
  for (const Segment2& e : m.edges) {
    const Point2 a = v.toPixel(e.a);
    const Point2 b = v.toPixel(e.b);
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
  }
  cairo_stroke(cr);
  if (m.trajectory.size() >= 2) {
    c.colour(kTrajectory);
    cairo_set_line_width(cr, 2.0);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (std::size_t i = 0; i < m.trajectory.size(); ++i) {
      const Point2 p = v.toPixel(m.trajectory[i]);
      if (i == 0)
        cairo_move_to(cr, p.x, p.y);
      else
        cairo_line_to(cr, p.x, p.y);
    }
    cairo_stroke(cr);
  }
  for (const Point2 p : m.waypoints) drawSymbol(c, Symbol::Waypoint, v.toPixel(p).x, v.toPixel(p).y, marker);
  for (const Point2 p : m.frontiers) drawSymbol(c, Symbol::Frontier, v.toPixel(p).x, v.toPixel(p).y, marker);
  for (const Point2 p : m.removed) drawSymbol(c, Symbol::Removed, v.toPixel(p).x, v.toPixel(p).y, marker);
  if (m.start) drawSymbol(c, Symbol::Start, v.toPixel(*m.start).x, v.toPixel(*m.start).y, marker);
  for (const Point2 p : m.collisions) drawSymbol(c, Symbol::Collision, v.toPixel(p).x, v.toPixel(p).y, marker);

  drawAxes(c, v, frame_w, frame_h);
  if (!m.title.empty()) {
    c.colour(kInk);
    c.font(17.0, true);
    c.text(m.title, v.left_px + frame_w / 2.0, 30.0, HAlign::Centre, VAlign::Baseline);
  }

  // Legend rows, centred under the x label.
  c.font(kLegendFont);
  double y = v.top_px + frame_h + kAxisBelow + 8.0 + kLegendRow / 2.0;
  for (const auto& row : f.rows) {
    double total = 0.0;
    for (const std::size_t i : row) total += entryWidth(c, f.legend[i]) + (total > 0.0 ? kEntryGap : 0.0);
    double x = std::max(10.0, (f.layout.width_px - total) / 2.0);
    for (const std::size_t i : row) {
      drawSymbol(c, f.legend[i].symbol, x + kSymbolWidth / 2.0, y, 4.5);
      c.font(kLegendFont);
      c.colour(kInk);
      c.text(f.legend[i].text, x + kSymbolWidth + kSymbolGap, y, HAlign::Left, VAlign::Middle);
      x += entryWidth(c, f.legend[i]) + kEntryGap;
    }
    y += kLegendRow;
  }
  return c.writePng(png_path);
}

}  // namespace omnitopo::report
