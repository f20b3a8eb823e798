#include "omnitopo/planner/local/front_end.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>

#include "omnitopo/core/segment.h"

namespace omnitopo::planner {

namespace {

// The largest s in [0, 1] such that a + s (b - a) and the point `room` metres further on in the direction of
// a-b both lie in box: each face is moved in by room times the direction's component towards it, so a window
// that is thin in z does not stop level flight. 0 when a itself has no such room.
double stayInsideWithRoom(const Vec3& a, const Vec3& b, const Eigen::AlignedBox3d& box, double room) {
  const double L = (b - a).norm();
  if (L <= 0.0) return 1.0;
  const Vec3 u = (b - a) / L;
  double s = 1.0;
  for (int d = 0; d < 3; ++d) {
    const double step = b[d] - a[d];
    if (step > 0.0) s = std::min(s, (box.max()[d] - room * u[d] - a[d]) / step);
    if (step < 0.0) s = std::min(s, (box.min()[d] - room * u[d] - a[d]) / step);
  }
  return std::clamp(s, 0.0, 1.0);
}

}  // namespace

Status FrontEndConfig::validate() const {
  if (!(std::isfinite(horizon_m) && horizon_m > 0.0))
    return Error{"must be finite and positive", "front_end.horizon_m"};
  if (!(std::isfinite(window_edge_m) && window_edge_m >= 0.0))
    return Error{"must be finite and ≥ 0", "front_end.window_edge_m"};
  if (!(std::isfinite(margin_m) && margin_m >= 0.0)) return Error{"must be finite and ≥ 0", "front_end.margin_m"};
  if (!(std::isfinite(escape_m) && escape_m >= 0.0)) return Error{"must be finite and ≥ 0", "front_end.escape_m"};
  if (!(std::isfinite(goal_shift_m) && goal_shift_m >= 0.0))
    return Error{"must be finite and ≥ 0", "front_end.goal_shift_m"};
  if (!(std::isfinite(goal_margin_m) && goal_margin_m >= margin_m))
    return Error{"must be finite and ≥ margin_m", "front_end.goal_margin_m"};
  return rrt.validate();
}

std::size_t nodeAfterNearestLeg(const std::vector<Vec3>& path, const Vec3& p) {
  std::size_t next = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    if (const double d = distanceToSegment(p, path[k], path[k + 1]); d < best) {
      best = d;
      next = k + 1;
    }
  return next;
}

std::vector<Vec3> joinGuide(const Vec3& start, const std::vector<Vec3>& guide) {
  OMNITOPO_EXPECTS("LOCAL-3", !guide.empty());
  std::vector<Vec3> out{start};
  for (std::size_t k = nodeAfterNearestLeg(guide, start); k < guide.size(); ++k)
    if ((guide[k] - out.back()).norm() > 1e-9) out.push_back(guide[k]);
  if (out.size() == 1) out.push_back(start);
  return out;
}

namespace {

// Level unit directions, every 360/16 degrees from +x.
std::vector<Vec3> levelDirections() {
  constexpr int kAzimuths = 16;
  std::vector<Vec3> out;
  for (int i = 0; i < kAzimuths; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kAzimuths;
    out.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  return out;
}

// The first ring (half-cell steps up to `radius`) around c with a point that `accept` takes, and on it the
// accepted point of least `rank`; nullopt when no ring has one.
std::optional<Vec3> nearestRingPoint(const LocalGrid& grid, const Vec3& c, double radius,
                                     const std::vector<Vec3>& directions,
                                     const std::function<bool(const Vec3&)>& accept,
                                     const std::function<double(const Vec3&)>& rank) {
  const double step = 0.5 * grid.config().resolution;
  const int rings = static_cast<int>(std::floor(radius / step + 1e-9));
  for (int ring = 1; ring <= rings; ++ring) {
    std::optional<Vec3> best;
    double best_rank = std::numeric_limits<double>::infinity();
    for (const Vec3& d : directions) {
      const Vec3 e = c + ring * step * d;
      if (const double r = rank(e); r < best_rank && accept(e)) {
        best = e;
        best_rank = r;
      }
    }
    if (best) return best;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Vec3> escapePoint(const LocalGrid& grid, const Vec3& start, const Vec3& toward,
                                const FrontEndConfig& cfg) {
  const double at_start = grid.clearanceBound(start);
  if (!(at_start > 0.0)) return std::nullopt;
  const double floor = std::min(at_start, grid.vehicleRadius());
  const auto no_nearer = [&](const Vec3& p) { return grid.clearanceBound(p) >= floor; };
  const Vec3 preferred = (toward - start).norm() > 1e-9 ? Vec3((toward - start).normalized()) : Vec3::UnitX();
  std::vector<Vec3> directions = levelDirections();
  directions.push_back(Vec3::UnitZ());
  directions.push_back(-Vec3::UnitZ());
  return nearestRingPoint(
      grid, start, cfg.escape_m, directions,
      [&](const Vec3& e) {
        return grid.free(e, cfg.margin_m) &&
               ompl_front::segmentValid(start, e, no_nearer, 0.5 * grid.config().resolution);
      },
      [&](const Vec3& e) { return -(e - start).dot(preferred); });
}

Result<FrontEndPath> frontEndPath(const LocalGrid& grid, const Vec3& start, const std::vector<Vec3>& guide,
                                  const FrontEndConfig& cfg) {
  OMNITOPO_EXPECTS("LOCAL-3", cfg.validate().ok() && !guide.empty());
  auto free = [&](const Vec3& p) { return grid.free(p, cfg.margin_m); };
  const std::vector<Vec3> joined = joinGuide(start, guide);
  if (!free(start)) {
    // Too near an obstacle to plan with the margin, but not inside the inflated one: straight out first (a
    // start inside it is the local planner's to handle: no certified trajectory starts there).
    const std::optional<Vec3> out_of = grid.free(start) ? escapePoint(grid, start, joined[1], cfg) : std::nullopt;
    if (!out_of) return Error{"the vehicle's position is not free in the local grid", "front_end.start"};
    auto rest = frontEndPath(grid, *out_of, guide, cfg);
    if (!rest.ok()) return rest.error();
    FrontEndPath out = std::move(rest).value();
    out.points.insert(out.points.begin(), start);
    out.escaped = true;
    OMNITOPO_ENSURES("LOCAL-3",
                     free(out.points[1]) && ompl_front::segmentValid(
                                                start, out.points[1], [&](const Vec3& p) { return grid.free(p); },
                                                0.5 * grid.config().resolution));
    return out;
  }
  FrontEndPath out;
  out.points.push_back(start);
  out.reaches_guide_end = true;
  double length = 0.0;
  // Resting needs no room beyond the end, only half a cell inside the window (a curve that ends at rest on the
  // window's face would leave it by rounding).
  const double half_cell = 0.5 * grid.config().resolution;
  const Eigen::AlignedBox3d inset(grid.window().min() + Vec3::Constant(half_cell),
                                  grid.window().max() - Vec3::Constant(half_cell));
  for (std::size_t k = 1; k < joined.size(); ++k) {
    const Vec3& a = out.points.back();
    const Vec3& b = joined[k];
    const double L = (b - a).norm();
    const double horizon = L > 0.0 ? (cfg.horizon_m - length) / L : 1.0;
    const double room = stayInsideWithRoom(a, b, grid.window(), cfg.window_edge_m);
    if (std::min(horizon, room) >= 1.0) {
      out.points.push_back(b);
      length += L;
      continue;
    }
    const double rest = inset.contains(a) ? stayInsideWithRoom(a, b, inset, 0.0) : 0.0;
    out.reaches_guide_end = k + 1 == joined.size() && std::min(horizon, rest) >= 1.0;
    // A free end with room to brake beyond it while that still gains a cell; else (the guide leaves the flight
    // volume, or turns towards a face too near to brake before) an end at rest as far as the window allows.
    out.cut = !out.reaches_guide_end && std::min(horizon, room) * L >= grid.config().resolution;
    const double s = out.reaches_guide_end ? 1.0 : (out.cut ? std::min(horizon, room) : std::min(horizon, rest));
    if (s > 0.0) out.points.push_back(a + s * (b - a));
    break;
  }
  // An end at rest wants room around it: the vehicle stays there, and a visit there looks for frontiers along
  // corridors of the vehicle's width. One without goal_margin_m moves to the nearest point within goal_shift_m
  // that has it (level, nearest the path on a ring), else, when it is not free, to the nearest free one.
  if (!out.cut && out.points.size() >= 2) {
    const Vec3 from = out.points[out.points.size() - 2], end = out.points.back();
    const auto roomy = [&](const Vec3& p) { return grid.free(p, cfg.goal_margin_m); };
    const auto nearer_path = [&](const Vec3& e) { return (e - from).norm(); };
    std::optional<Vec3> moved;
    if (!roomy(end)) moved = nearestRingPoint(grid, end, cfg.goal_shift_m, levelDirections(), roomy, nearer_path);
    if (!moved && !free(end))
      moved = nearestRingPoint(grid, end, cfg.goal_shift_m, levelDirections(), free, nearer_path);
    if (moved) {
      out.points.back() = *moved;
      out.reaches_guide_end = false;
    }
  }
  if (out.points.size() == 1) out.points.push_back(start);
  // Pull an end that lies in an obstacle back along the path to the last free point.
  const double step = 0.5 * grid.config().resolution;
  while (!free(out.points.back())) {
    out.reaches_guide_end = false;
    const Vec3 a = out.points[out.points.size() - 2], b = out.points.back();
    if ((b - a).norm() <= step) {
      out.points.pop_back();
      if (out.points.size() == 1) return Error{"no point of the clipped guide is free", "front_end.goal"};
    } else {
      out.points.back() = b + step * (a - b).normalized();
    }
  }
  for (std::size_t k = 0; k + 1 < out.points.size(); ++k) {
    if (ompl_front::segmentValid(out.points[k], out.points[k + 1], free, step)) continue;
    const Eigen::AlignedBox3d bounds = grid.window();
    auto way = ompl_front::findPath(out.points[k], out.points.back(), bounds, free, cfg.rrt);
    if (!way.ok()) return Error{way.error().describe(), "front_end.rrt"};
    out.points.resize(k + 1);
    out.points.insert(out.points.end(), way.value().begin() + 1, way.value().end());
    out.used_rrt = true;
    break;
  }
  if (out.points.size() == 1) out.points.push_back(start);
  OMNITOPO_ENSURES("LOCAL-3", (out.points.front() - start).norm() == 0.0 && free(out.points.back()));
  return out;
}

}  // namespace omnitopo::planner
