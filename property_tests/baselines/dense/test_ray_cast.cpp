// Properties of the dense baseline's ray casting (baselines/dense/ray_cast.h) against simple code: a fine-step
// marcher, a segment-box test, and the fusion rules of the occupancy grid.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <set>

#include "omnitopo/baselines/dense/occupancy_grid.h"

namespace omnitopo::dense {
namespace {

struct SmallGrid {
  Vec3 origin;
  double res;
  Cell dims;
};

SmallGrid randomGrid() {
  return SmallGrid{Vec3(-0.7, 0.3, -1.1), *rc::gen::inRange(1, 6) * 0.1,
                   Cell(*rc::gen::inRange(1, 20), *rc::gen::inRange(1, 20), *rc::gen::inRange(1, 20))};
}

// A point in the grid's box grown by `slack` metres on every side.
Vec3 randomPoint(const SmallGrid& g, double slack) {
  Vec3 p;
  for (int k = 0; k < 3; ++k) {
    const double extent = g.dims[k] * g.res;
    p[k] = g.origin[k] - slack + *rc::gen::inRange(0, 100001) * 1e-5 * (extent + 2 * slack);
  }
  return p;
}

Cell cellOf(const SmallGrid& g, const Vec3& p) {
  const Vec3 q = (p - g.origin) / g.res;
  return Cell(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())),
              static_cast<int>(std::floor(q.z())));
}

bool inside(const SmallGrid& g, const Cell& c) { return (c.array() >= 0).all() && (c.array() < g.dims.array()).all(); }

std::vector<Cell> walk(const SmallGrid& g, const Vec3& a, const Vec3& b) {
  std::vector<Cell> cells;
  traverseSegment(g.origin, g.res, g.dims, a, b, [&](const Cell& c) { cells.push_back(c); });
  return cells;
}

bool segmentTouchesCell(const SmallGrid& g, const Vec3& a, const Vec3& b, const Cell& c) {
  const double eps = 1e-9;
  const Vec3 lo = g.origin + c.cast<double>() * g.res - Vec3::Constant(eps);
  const Vec3 hi = g.origin + (c.cast<double>() + Vec3::Ones()) * g.res + Vec3::Constant(eps);
  double t0 = 0.0, t1 = 1.0;
  return clipSegment(a, b, lo, hi, t0, t1);
}

}  // namespace

RC_GTEST_PROP(DenseRayCast, walkIsAChainOfDistinctCellsFromStartToEnd, ()) {
  const SmallGrid g = randomGrid();
  const Vec3 a = randomPoint(g, 0.0), b = randomPoint(g, 0.0);
  const Cell ca = cellOf(g, a), cb = cellOf(g, b);
  RC_PRE(inside(g, ca) && inside(g, cb));
  const std::vector<Cell> cells = walk(g, a, b);
  RC_ASSERT(!cells.empty());
  RC_ASSERT(cells.front() == ca);
  RC_ASSERT(cells.back() == cb);
  RC_ASSERT(static_cast<int>(cells.size()) == (cb - ca).cwiseAbs().sum() + 1);
  std::set<std::array<int, 3>> seen;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    RC_ASSERT(inside(g, cells[k]));
    RC_ASSERT(seen.insert({cells[k].x(), cells[k].y(), cells[k].z()}).second);
    if (k > 0) RC_ASSERT((cells[k] - cells[k - 1]).cwiseAbs().sum() == 1);
  }
}

RC_GTEST_PROP(DenseRayCast, everyCellVisitedTouchesTheSegmentAndEverySampledPointsCellIsVisited, ()) {
  const SmallGrid g = randomGrid();
  const Vec3 a = randomPoint(g, 1.0), b = randomPoint(g, 1.0);
  const std::vector<Cell> cells = walk(g, a, b);
  std::set<std::array<int, 3>> visited;
  for (const Cell& c : cells) {
    RC_ASSERT(inside(g, c));
    RC_ASSERT(segmentTouchesCell(g, a, b, c));
    visited.insert({c.x(), c.y(), c.z()});
  }
  // The reference: march in steps of 1/1000 of a cell, skipping points within 1e-6 m of a cell face (where
  // either neighbour is a correct answer).
  const double L = (b - a).norm();
  const int n = std::max(1, static_cast<int>(L / g.res * 1000.0));
  for (int k = 0; k <= n; ++k) {
    const Vec3 p = a + (b - a) * (static_cast<double>(k) / n);
    const Vec3 q = (p - g.origin) / g.res;
    if (((q.array() - q.array().round()).abs() * g.res < 1e-6).any()) continue;
    const Cell c = cellOf(g, p);
    if (!inside(g, c)) continue;
    RC_ASSERT(visited.count({c.x(), c.y(), c.z()}) == 1u);
  }
}

// Fusion: a return's cell gains evidence, the cells before it lose some; within one frame each cell is updated
// once and a hit wins over misses; three hits make Occupied and two misses Free (GridConfig defaults).
RC_GTEST_PROP(DenseRayCast, fusionMarksTheRayFreeAndItsEndOccupied, ()) {
  const Box bounds{Vec3::Zero(), Vec3(3.0, 3.0, 2.0)};
  auto grid = OccupancyGrid::create(bounds, GridConfig{});
  RC_ASSERT(grid.ok());
  OccupancyGrid& g = grid.value();
  const Vec3 from(0.55 + *rc::gen::inRange(0, 100) * 0.01, 0.55 + *rc::gen::inRange(0, 100) * 0.01, 1.05);
  const Vec3 to(2.45 - *rc::gen::inRange(0, 50) * 0.01, 1.0 + *rc::gen::inRange(0, 150) * 0.01,
                0.3 + *rc::gen::inRange(0, 140) * 0.01);
  RC_PRE(g.cellOf(from) != g.cellOf(to));
  std::vector<std::size_t> before;
  traverseSegment(g.origin(), g.resolution(), g.dims(), from, to, [&](const Cell& c) {
    if (c != g.cellOf(to)) before.push_back(g.index(c));
  });
  const std::size_t end = g.index(g.cellOf(to));
  for (int frame = 1; frame <= 3; ++frame) {
    g.beginFrame();
    g.addFree(from, to);
    g.addHit(to);
    g.addFree(from, to);  // the same ray twice in a frame counts once
    g.addHit(to);
    const CellBox box = g.endFrame();
    RC_ASSERT(!box.empty());
    RC_ASSERT(g.logOdds(end) == frame * std::lround(std::log(0.65 / 0.35) / OccupancyGrid::kLogOddsUnit));
    for (const std::size_t i : before) RC_ASSERT(g.state(i) == (frame >= 2 ? CellState::Free : CellState::Unknown));
  }
  RC_ASSERT(g.state(end) == CellState::Occupied);
  // A miss ray through the end cell in the same frame as a hit there: the hit wins.
  const std::int8_t l = g.logOdds(end);
  g.beginFrame();
  g.addFree(from, to + (to - from).normalized() * 0.5);
  g.addHit(to);
  g.endFrame();
  RC_ASSERT(g.logOdds(end) >= l);
}

TEST(DenseRayCast, segmentsOutsideTheGridVisitNothing) {
  const SmallGrid g{Vec3::Zero(), 0.1, Cell(10, 10, 10)};
  EXPECT_TRUE(walk(g, Vec3(-1, -1, -1), Vec3(-0.5, 2, -0.2)).empty());
  EXPECT_TRUE(walk(g, Vec3(2, 0.5, 0.5), Vec3(3, 0.5, 0.5)).empty());
  EXPECT_EQ(walk(g, Vec3(-1, 0.55, 0.55), Vec3(2, 0.55, 0.55)).size(), 10u);
}

}  // namespace omnitopo::dense
