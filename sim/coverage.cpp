#include "omnitopo/sim/coverage.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace omnitopo::sim {

namespace {
/// Cell index range per axis whose centres are inside the bounds.
struct InBounds {
  Cell lo, hi;
  bool contains(const Cell& c) const { return (c.array() >= lo.array()).all() && (c.array() <= hi.array()).all(); }
};

InBounds inBounds(const GroundTruth& gt) {
  InBounds b;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::ceil((gt.bounds().min[k] - gt.origin()[k]) / gt.resolution() - 0.5);
    const double hi = std::floor((gt.bounds().max[k] - gt.origin()[k]) / gt.resolution() - 0.5);
    b.lo[k] = static_cast<int>(std::max(lo, 0.0));
    b.hi[k] = static_cast<int>(std::min(hi, static_cast<double>(gt.dims()[k] - 1)));
  }
  return b;
}
}  // namespace

Result<ReachableSet> computeReachable(const GroundTruth& gt, const Vec3& start, double vehicle_radius) {
  if (!(vehicle_radius >= 0.0) || !std::isfinite(vehicle_radius))
    return Error{"must be a finite number of metres >= 0", "vehicle_radius"};
  if (!start.allFinite()) return Error{"is not finite", "start"};
  OMNITOPO_EXPECTS("SIM-6", gt.cellCount() < std::numeric_limits<std::uint32_t>::max());
  const InBounds box = inBounds(gt);
  const Cell s = gt.cellOf(start);
  if (!box.contains(s)) return Error{"start is outside the bounds of the ground truth", "start"};
  if (!gt.isSphereFree(start, vehicle_radius))
    return Error{"start is not free in the ground truth: the vehicle sphere of radius " +
                     std::to_string(vehicle_radius) + " m there intersects an occupied cell",
                 "start"};
  ReachableSet out;
  out.vehicle_radius = vehicle_radius;
  out.centres = CellSet(gt.cellCount());
  out.volume = CellSet(gt.cellCount());
  // Seed: the start's cell, or the nearest of its 26 neighbours whose centre admits the sphere.
  std::vector<std::uint32_t> stack;
  double best = std::numeric_limits<double>::infinity();
  Cell seed = s;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell c = s + Cell(dx, dy, dz);
        if (!box.contains(c) || !gt.isSphereFreeAtCell(c, vehicle_radius)) continue;
        const double d = (gt.cellCenter(c) - start).norm();
        if (d < best) {
          best = d;
          seed = c;
        }
      }
  if (!std::isfinite(best))
    return Error{
        "no cell next to the start admits the vehicle sphere of radius " + std::to_string(vehicle_radius) + " m",
        "start"};
  out.centres.insert(gt.index(seed));
  stack.push_back(static_cast<std::uint32_t>(gt.index(seed)));
  while (!stack.empty()) {
    const Cell c = gt.cellAt(stack.back());
    stack.pop_back();
    for (int k = 0; k < 3; ++k)
      for (int step = -1; step <= 1; step += 2) {
        Cell n = c;
        n[k] += step;
        if (n[k] < box.lo[k] || n[k] > box.hi[k]) continue;
        const std::size_t i = gt.index(n);
        if (out.centres.test(i) || !gt.isSphereFreeAtCell(n, vehicle_radius)) continue;
        out.centres.insert(i);
        stack.push_back(static_cast<std::uint32_t>(i));
      }
  }
  // Dilation: every cell whose centre is within the radius of a reachable centre (such a cell is free, since
  // the sphere there is). Only centres on the border of the set can add cells.
  std::vector<Cell> stencil;
  const int m = static_cast<int>(std::floor(vehicle_radius / gt.resolution()));
  for (int dz = -m; dz <= m; ++dz)
    for (int dy = -m; dy <= m; ++dy)
      for (int dx = -m; dx <= m; ++dx)
        if (std::sqrt(dx * dx + dy * dy + dz * dz) * gt.resolution() <= vehicle_radius)
          stencil.emplace_back(dx, dy, dz);
  for (std::size_t i = 0; i < gt.cellCount(); ++i) {
    if (!out.centres.test(i)) continue;
    const Cell c = gt.cellAt(i);
    bool border = false;
    for (int k = 0; k < 3 && !border; ++k)
      for (int step = -1; step <= 1; step += 2) {
        Cell n = c;
        n[k] += step;
        if (!box.contains(n) || !out.centres.test(gt.index(n))) border = true;
      }
    if (!border) {
      out.volume.insert(i);
      continue;
    }
    for (const Cell& d : stencil) {
      const Cell n = c + d;
      if (!box.contains(n)) continue;
      const std::size_t j = gt.index(n);
      OMNITOPO_INVARIANT("SIM-6", !gt.occupiedIndex(j));
      out.volume.insert(j);
    }
  }
  return out;
}

CoverageTracker::CoverageTracker(const GroundTruth& gt, ReachableSet reachable)
    : gt_(&gt), reachable_(std::move(reachable)), observed_(gt.cellCount()) {
  OMNITOPO_EXPECTS("SIM-6", reachable_.volume.universe() == gt.cellCount());
}

void CoverageTracker::observeRays(const Eigen::Isometry3d& T_W_B_true, const std::vector<Vec3>& dirs_B, double d_max) {
  const Vec3 origin = T_W_B_true.translation();
  const Eigen::Matrix3d R = T_W_B_true.linear();
  for (const Vec3& d_B : dirs_B) {
    const Vec3 d_W = R * d_B;
    gt_->traverse(origin, d_W, d_max, [this](std::size_t i) { markObserved(i); });
  }
}

double CoverageTracker::coverage() const noexcept {
  const std::size_t n = reachable_.volume.count();
  const double c = n == 0 ? 0.0 : static_cast<double>(observed_reachable_) / static_cast<double>(n);
  OMNITOPO_ENSURES("SIM-6", c >= 0.0 && c <= 1.0);
  return c;
}

double CoverageTracker::exploredVolumeM3() const noexcept {
  const double r = gt_->resolution();
  return static_cast<double>(observed_reachable_) * r * r * r;
}

double CoverageTracker::reachableVolumeM3() const noexcept {
  const double r = gt_->resolution();
  return static_cast<double>(reachable_.volume.count()) * r * r * r;
}

}  // namespace omnitopo::sim
