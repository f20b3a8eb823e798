#include "planner/local/front_end.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omnitopo::planner {

namespace {

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double L2 = d.squaredNorm();
  const double s = L2 > 0.0 ? std::clamp((p - a).dot(d) / L2, 0.0, 1.0) : 0.0;
  return (a + s * d - p).norm();
}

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
  return rrt.validate();
}

std::vector<Vec3> joinGuide(const Vec3& start, const std::vector<Vec3>& guide) {
  OMNITOPO_EXPECTS("LOCAL-3", !guide.empty());
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < guide.size(); ++k)
    if (const double d = distanceToSegment(start, guide[k], guide[k + 1]); d < best) {
      best = d;
      nearest = k + 1;
    }
  std::vector<Vec3> out{start};
  for (std::size_t k = nearest; k < guide.size(); ++k)
    if ((guide[k] - out.back()).norm() > 1e-9) out.push_back(guide[k]);
  if (out.size() == 1) out.push_back(start);
  return out;
}

Result<FrontEndPath> frontEndPath(const LocalGrid& grid, const Vec3& start, const std::vector<Vec3>& guide,
                                  const FrontEndConfig& cfg) {
  OMNITOPO_EXPECTS("LOCAL-3", cfg.validate().ok() && !guide.empty());
  auto free = [&](const Vec3& p) { return grid.free(p, cfg.margin_m); };
  if (!free(start)) return Error{"the vehicle's position is not free in the local grid", "front_end.start"};
  const std::vector<Vec3> joined = joinGuide(start, guide);
  FrontEndPath out;
  out.points.push_back(start);
  out.reaches_guide_end = true;
  double length = 0.0;
  for (std::size_t k = 1; k < joined.size(); ++k) {
    const Vec3& a = out.points.back();
    const double L = (joined[k] - a).norm();
    double s = stayInsideWithRoom(a, joined[k], grid.window(), cfg.window_edge_m);
    if (L > 0.0) s = std::min(s, (cfg.horizon_m - length) / L);
    if (s < 1.0) {
      out.reaches_guide_end = false;
      if (s > 0.0) out.points.push_back(a + s * (joined[k] - a));
      break;
    }
    out.points.push_back(joined[k]);
    length += L;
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
