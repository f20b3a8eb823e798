// Writes sample figures to look at: a fake 120 x 53 m tunnel map, a 10 x 4 m corridor, a narrow shaft, a
// two-method coverage plot and coverage | volume panels. Usage: omnitopo_plot_samples [DIR].
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "omnitopo/app/report/line_plot.h"
#include "omnitopo/app/report/top_down_map.h"

namespace {

using namespace omnitopo::report;

struct Corridor {
  Point2 a;
  Point2 b;
  double width_m;
};

double distanceToSegment(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::fmax(0.0, std::fmin(1.0, t));
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/// A raster of bounds at res: occupied except inside the corridors; free cells near the path are observed.
OccupancySlice carve(const Bounds2& b, double res, const std::vector<Corridor>& corridors,
                     const std::vector<Point2>& path, double sensor_range_m) {
  OccupancySlice r;
  r.origin = b.min;
  r.resolution_m = res;
  r.width = static_cast<int>(std::lround((b.max.x - b.min.x) / res));
  r.height = static_cast<int>(std::lround((b.max.y - b.min.y) / res));
  r.cells.assign(static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height), cell::kOccupied);
  for (int iy = 0; iy < r.height; ++iy) {
    for (int ix = 0; ix < r.width; ++ix) {
      const Point2 p{b.min.x + (ix + 0.5) * res, b.min.y + (iy + 0.5) * res};
      bool free = false;
      for (const Corridor& c : corridors) free = free || distanceToSegment(p, c.a, c.b) < c.width_m / 2.0;
      if (!free) continue;
      bool seen = false;
      for (std::size_t k = 1; k < path.size() && !seen; ++k) {
        seen = distanceToSegment(p, path[k - 1], path[k]) < sensor_range_m;
      }
      r.cells[static_cast<std::size_t>(iy) * r.width + ix] = seen ? cell::kObserved : cell::kFree;
    }
  }
  return r;
}

/// Points every step_m along a polyline.
std::vector<Point2> resample(const std::vector<Point2>& path, double step_m) {
  std::vector<Point2> out{path.front()};
  double carry = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double len = std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
    for (double s = step_m - carry; s <= len; s += step_m) {
      const double t = s / len;
      out.push_back({path[k - 1].x + t * (path[k].x - path[k - 1].x), path[k - 1].y + t * (path[k].y - path[k - 1].y)});
    }
    carry = std::fmod(carry + len, step_m);
  }
  return out;
}

bool report(const omnitopo::Status& st, const std::string& what) {
  if (!st.ok()) {
    std::fprintf(stderr, "%s: %s\n", what.c_str(), st.error().describe().c_str());
    return false;
  }
  std::printf("wrote %s\n", what.c_str());
  return true;
}

TopDownMap tunnel() {
  const std::vector<Corridor> corridors{
      {{4, 26}, {30, 26}, 4.0},  {{30, 26}, {55, 40}, 3.0}, {{55, 40}, {85, 40}, 5.0},  {{85, 40}, {115, 46}, 3.0},
      {{30, 26}, {40, 8}, 2.5},  {{40, 8}, {75, 10}, 4.0},  {{75, 10}, {112, 12}, 3.0}, {{85, 40}, {75, 10}, 2.5},
      {{75, 10}, {95, 26}, 2.0}, {{55, 40}, {60, 50}, 2.0}, {{112, 12}, {116, 30}, 2.5}};
  const std::vector<Point2> path{{4.5, 26},  {30, 26},   {55, 40},   {85, 40},  {115, 46},  {85, 40},
                                 {75, 10.3}, {95, 25.5}, {75, 10.3}, {112, 12}, {115.5, 29}};
  TopDownMap m;
  m.title = "tunnel 120 x 53 m (fake data)";
  m.bounds = Bounds2{{0, 0}, {120, 53}};
  m.raster = carve(*m.bounds, 0.1, corridors, path, 6.0);
  m.trajectory = resample(path, 0.5);
  m.waypoints = resample(path, 4.0);
  for (std::size_t k = 1; k < m.waypoints.size(); ++k) m.edges.push_back({m.waypoints[k - 1], m.waypoints[k]});
  m.frontiers = {{40, 8.5}, {50, 9}, {59.5, 49}};
  m.edges.push_back({{30, 26}, {40, 8.5}});
  m.edges.push_back({{55, 40}, {59.5, 49}});
  m.start = path.front();
  m.removed = {{66, 30}};
  return m;
}

TopDownMap corridor() {
  const std::vector<Corridor> corridors{{{0.4, 2.0}, {9.6, 2.0}, 3.2}, {{6.5, 2.0}, {6.5, 3.6}, 1.0}};
  const std::vector<Point2> path{{0.8, 2.0}, {3.0, 2.3}, {5.0, 1.6}, {7.2, 2.0}};
  TopDownMap m;
  m.title = "corridor 10 x 4 m (fake data)";
  m.bounds = Bounds2{{0, 0}, {10, 4}};
  OccupancySlice r = carve(*m.bounds, 0.1, corridors, path, 2.0);
  for (int iy = 12; iy < 20; ++iy) {  // a pillar
    for (int ix = 40; ix < 46; ++ix) r.cells[static_cast<std::size_t>(iy) * r.width + ix] = cell::kOccupied;
  }
  m.raster = r;
  m.trajectory = resample(path, 0.1);
  m.waypoints = {{0.8, 2.0}, {3.0, 2.3}, {5.0, 1.6}, {7.2, 2.0}};
  for (std::size_t k = 1; k < m.waypoints.size(); ++k) m.edges.push_back({m.waypoints[k - 1], m.waypoints[k]});
  m.frontiers = {{9.0, 2.2}, {6.5, 3.2}};
  m.edges.push_back({{7.2, 2.0}, {9.0, 2.2}});
  m.edges.push_back({{7.2, 2.0}, {6.5, 3.2}});
  m.start = Point2{0.8, 2.0};
  m.removed = {{5.6, 0.6}};
  m.collisions = {{7.2, 2.0}};
  return m;
}

TopDownMap shaft() {
  const std::vector<Corridor> corridors{{{1.5, 0.5}, {1.5, 19.5}, 2.0}};
  const std::vector<Point2> path{{1.5, 1.0}, {1.5, 12.0}};
  TopDownMap m;
  m.title = "shaft 3 x 20 m";
  m.bounds = Bounds2{{0, 0}, {3, 20}};
  m.raster = carve(*m.bounds, 0.1, corridors, path, 3.0);
  m.trajectory = path;
  m.waypoints = resample(path, 3.0);
  m.frontiers = {{1.5, 16.0}};
  m.start = path.front();
  m.max_long_side_px = 900;
  return m;
}

Series curve(const std::string& name, double final_value, double tau_s, double end_s) {
  Series s{name, {}, {}, {}, false};
  // Coverage never falls: a saturating curve with plateaus where the vehicle flies through known space.
  for (double t = 0.0; t <= end_s + 1e-9; t += 2.0) {
    s.x.push_back(t);
    const double warped = t - 6.0 * std::sin(t / 12.0);
    s.y.push_back(final_value * (1.0 - std::exp(-warped / tau_s)) / (1.0 - std::exp(-end_s / tau_s)));
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : "/tmp/omnitopo_plot_samples";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  bool ok = true;
  ok &= report(drawTopDownMap(tunnel(), (dir / "map_tunnel.png").string()), (dir / "map_tunnel.png").string());
  // The tunnel as a planner sees it: what was not observed is unknown, rock included.
  TopDownMap seen = tunnel();
  seen.title = "tunnel as seen by the planner (fake data)";
  for (std::uint8_t& c : seen.raster->cells) c = c == cell::kObserved ? cell::kFree : cell::kUnknown;
  ok &= report(drawTopDownMap(seen, (dir / "map_tunnel_seen.png").string()), (dir / "map_tunnel_seen.png").string());
  ok &= report(drawTopDownMap(corridor(), (dir / "map_corridor.png").string()), (dir / "map_corridor.png").string());
  ok &= report(drawTopDownMap(shaft(), (dir / "map_shaft.png").string()), (dir / "map_shaft.png").string());

  LinePlot coverage;
  coverage.title = "Coverage over time, tunnel";
  coverage.x_label = "sim time [s]";
  coverage.y_label = "coverage [%]";
  coverage.y_range = AxisRange{0.0, 100.0};
  coverage.series = {curve("topo", 97.8, 70.0, 236.0), curve("dense", 96.1, 120.0, 318.0)};
  ok &= report(plotSeries(coverage, (dir / "coverage.png").string()), (dir / "coverage.png").string());

  LinePlot volume = coverage;
  volume.title = "Explored volume over time, tunnel";
  volume.y_label = "explored volume [m³]";
  volume.y_range.reset();
  volume.series = {curve("topo", 2841.0, 70.0, 236.0), curve("dense", 2790.0, 120.0, 318.0)};
  ok &= report(plotPanels({coverage, volume}, (dir / "coverage_volume.png").string()),
               (dir / "coverage_volume.png").string());
  return ok ? 0 : 1;
}
