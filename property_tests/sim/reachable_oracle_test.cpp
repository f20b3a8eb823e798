// The reachable set (SIM-6) against a brute-force oracle that shares none of its shortcuts: sphere-free by the
// exact distance to every occupied cube (no distance transform), 6-connected by relaxing to a fixed point (no
// stack), the body's volume by comparing every pair of centres (no stencil, no border test). A flood fill that
// reaches too little (which inflates coverage) or too much fails here, not only one that reaches rock.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <vector>

#include "omnitopo/sim/coverage.h"

namespace omnitopo::sim {
namespace {

struct Oracle {
  std::vector<bool> centres, volume;
};

Oracle bruteForce(const GroundTruth& gt, const std::vector<bool>& occupied, const Cell& start, double r) {
  const std::size_t n = gt.cellCount();
  const Box& b = gt.bounds();
  auto inside = [&](std::size_t i) {
    const Vec3 c = gt.cellCenter(gt.cellAt(i));
    return (c.array() >= b.min.array()).all() && (c.array() <= b.max.array()).all();
  };
  std::vector<bool> fits(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (!inside(i)) continue;
    const Vec3 p = gt.cellCenter(gt.cellAt(i));
    bool free = true;
    for (std::size_t j = 0; j < n && free; ++j) {
      if (!occupied[j]) continue;
      const Vec3 lo = gt.origin() + gt.cellAt(j).cast<double>() * gt.resolution();
      const Vec3 nearest = p.cwiseMax(lo).cwiseMin(lo + Vec3::Constant(gt.resolution()));
      free = (nearest - p).squaredNorm() >= r * r;  // touching is free
    }
    fits[i] = free;
  }
  Oracle o;
  o.centres.assign(n, false);
  o.volume.assign(n, false);
  o.centres[gt.index(start)] = fits[gt.index(start)];
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (o.centres[i] || !fits[i]) continue;
      const Cell c = gt.cellAt(i);
      for (int k = 0; k < 3 && !o.centres[i]; ++k)
        for (int step : {-1, 1}) {
          Cell m = c;
          m[k] += step;
          if (gt.inGrid(m) && o.centres[gt.index(m)]) {
            o.centres[i] = grew = true;
            break;
          }
        }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!o.centres[i]) continue;
    for (std::size_t j = 0; j < n; ++j)
      if (inside(j) && (gt.cellCenter(gt.cellAt(j)) - gt.cellCenter(gt.cellAt(i))).norm() <= r) o.volume[j] = true;
  }
  return o;
}

// spec: SIM-6
RC_GTEST_PROP(SimReachableOracle, floodFillAndVolumeEqualTheBruteForceSets, ()) {
  const Cell dims(*rc::gen::inRange(6, 16), *rc::gen::inRange(6, 16), *rc::gen::inRange(3, 8));
  const double res = 0.1;
  std::vector<bool> occupied(static_cast<std::size_t>(dims.prod()), false);
  // Walls of whole cells: random boxes, some of them thin slabs with a hole (a doorway the body may or may not
  // pass), so the reachable set has parts cut off.
  const int boxes = *rc::gen::inRange(0, 8);
  for (int b = 0; b < boxes; ++b) {
    Cell lo, hi;
    for (int k = 0; k < 3; ++k) {
      lo[k] = *rc::gen::inRange(0, dims[k]);
      hi[k] = *rc::gen::inRange(lo[k], std::min(dims[k], lo[k] + 6));
    }
    const bool holed = *rc::gen::arbitrary<bool>();
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          if (holed && (x + y + z) % 4 == 0) continue;
          occupied[static_cast<std::size_t>(x + dims.x() * (y + dims.y() * z))] = true;
        }
  }
  const Vec3 origin(-0.3, 0.2, 0.0);
  // Bounds inside the grid by up to two cells on each side (SIM-6 (a): centres inside the bounds only), never
  // through a cell centre (a face through one is a rounding tie between the two definitions of "inside").
  Box bounds;
  for (int k = 0; k < 3; ++k) {
    bounds.min[k] = origin[k] + res * (*rc::gen::inRange(0, 20) * 0.1 + 0.03);
    bounds.max[k] = origin[k] + res * (dims[k] - *rc::gen::inRange(0, 20) * 0.1 - 0.03);
  }
  const GroundTruth gt = GroundTruth::fromOccupancy(origin, res, dims, occupied, bounds).value();
  // Radii between the cell multiples, so that no centre distance ties with the radius.
  const double r = res * (*rc::gen::element(0.37, 1.13, 1.61, 2.29));
  const Cell start(*rc::gen::inRange(0, dims.x()), *rc::gen::inRange(0, dims.y()), *rc::gen::inRange(0, dims.z()));
  const Vec3 p = gt.cellCenter(start);
  auto r_set = computeReachable(gt, p, r);
  const Oracle o = bruteForce(gt, occupied, start, r);
  if (!o.centres[gt.index(start)]) {
    RC_ASSERT(!r_set.ok());  // the start's own cell holds no sphere: no neighbour is nearer to its centre either
    RC_SUCCEED("start blocked: refused");
  }
  if (!r_set.ok()) RC_FAIL("refused a start the oracle admits: " + r_set.error().describe());
  const ReachableSet& got = r_set.value();
  std::size_t n_centres = 0;
  for (std::size_t i = 0; i < gt.cellCount(); ++i) {
    RC_ASSERT(got.centres.test(i) == o.centres[i]);
    RC_ASSERT(got.volume.test(i) == o.volume[i]);
    n_centres += o.centres[i] ? 1 : 0;
  }
  RC_TAG(n_centres == 1 ? "one centre" : n_centres * 2 > gt.cellCount() ? "most" : "some");
}

}  // namespace
}  // namespace omnitopo::sim
