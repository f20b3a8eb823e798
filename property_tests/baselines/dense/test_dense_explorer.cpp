// The dense baseline end to end on a small world: it finishes without a collision, what it marks free is free
// in the ground truth (up to the sensor noise), and its incrementally kept frontier equals a recomputation.

#include <gtest/gtest.h>

#include "omnitopo/app/explore/run_config.h"
#include "omnitopo/app/explore/simulation.h"
#include "omnitopo/baselines/dense/dense_explorer.h"
#include "omnitopo/harness/clock.h"
#include "omnitopo/sim/builtin_worlds.h"

namespace omnitopo::dense {
namespace {
struct CorridorRun {
  explore::RunRecord record;
  std::unique_ptr<DenseExplorer> explorer;
};

// The corridor world (10 x 4 x 2.5 m, a bend, a side room behind a 0.8 m door) explored by the baseline.
CorridorRun exploreCorridor(const sim::World& world, const sim::GroundTruth& gt, bool noise) {
  explore::RunConfig rc = explore::defaultRunConfig();
  rc.sensor.noise = noise;
  rc.sim.max_sim_time_s = 120.0;
  auto reachable = sim::computeReachable(gt, world.start, rc.vehicle.radius);
  EXPECT_TRUE(reachable.ok());
  sim::CoverageTracker tracker(gt, std::move(reachable).value());
  SensorLayout layout;
  layout.range_noise_k = noise ? rc.sensor.range_noise_k : 0.0;
  auto ex = DenseExplorer::create(rc.dense, Box{world.bounds.min, world.bounds.max}, layout, rc.vehicle,
                                  harness::steadySeconds);
  EXPECT_TRUE(ex.ok()) << (ex.ok() ? "" : ex.error().describe());
  CorridorRun run;
  run.explorer = std::make_unique<DenseExplorer>(std::move(ex).value());
  auto rec = explore::simulate(world, gt, tracker, *run.explorer, rc, {});
  EXPECT_TRUE(rec.ok());
  run.record = std::move(rec).value();
  return run;
}

// Free cells of the map whose centre is in an occupied ground-truth cell, and how far the deepest of them lies
// from ground-truth free space (metres, searched up to 1 m).
struct Disagreement {
  std::size_t free_cells = 0;
  std::size_t in_obstacles = 0;
  double deepest_m = 0.0;
};

Disagreement compare(const OccupancyGrid& map, const sim::GroundTruth& gt) {
  Disagreement d;
  for (std::size_t i = 0; i < map.cellCount(); ++i) {
    if (map.state(i) != CellState::Free) continue;
    ++d.free_cells;
    const Vec3 p = map.cellCenter(map.cellAt(i));
    if (!gt.occupiedAt(p)) continue;
    ++d.in_obstacles;
    double nearest = 1.0;
    const int r = static_cast<int>(std::ceil(1.0 / gt.resolution()));
    const sim::Cell c = gt.cellOf(p);
    for (int dz = -r; dz <= r; ++dz)
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const sim::Cell n = c + sim::Cell(dx, dy, dz);
          if (gt.inGrid(n) && !gt.occupied(n)) nearest = std::min(nearest, (gt.cellCenter(n) - p).norm());
        }
    d.deepest_m = std::max(d.deepest_m, nearest);
  }
  return d;
}

void expectFrontierMatchesRecomputation(const DenseExplorer& ex) {
  const OccupancyGrid& g = ex.grid();
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < g.cellCount(); ++i) {
    bool expected = false;
    if (g.state(i) == CellState::Free) {
      const Cell c = g.cellAt(i);
      for (const Cell& d :
           {Cell(1, 0, 0), Cell(-1, 0, 0), Cell(0, 1, 0), Cell(0, -1, 0), Cell(0, 0, 1), Cell(0, 0, -1)})
        if (g.inGrid(c + d) && !g.observed(g.index(c + d))) expected = true;
    }
    mismatches += expected != ex.frontiers().isFrontier(i) ? 1 : 0;
  }
  EXPECT_EQ(mismatches, 0u);
}

// A finished run left no cluster out for good without one more pass over the dormant ones.
void expectFinishedOnlyAfterAPassOverTheDormant(const DenseExplorer& ex) {
  const DenseStats& st = ex.stats();
  EXPECT_EQ(st.dormant_cells_left, ex.frontiers().dormantCount());
  if (st.dormant_cells_left > 0) {
    EXPECT_GE(st.wakes, 1u);
  }
  EXPECT_EQ(st.dormant_clusters, st.dormant_no_viewpoint + st.dormant_unreachable + st.dormant_not_cleared);
}

}  // namespace

// Without noise the map is exact up to the grids' discretisation: a free cell's centre may lie in an occupied
// ground-truth cell only where a ray grazed that cell's corner, so within one cell diagonal (0.18 m) of free space.
TEST(DenseExplorer, exactSensorCorridorFinishesAndItsFreeCellsAreFree) {
  const sim::World world = sim::makeCorridor();
  auto gt = sim::GroundTruth::build(world, explore::defaultRunConfig().ground_truth);
  ASSERT_TRUE(gt.ok());
  const CorridorRun run = exploreCorridor(world, gt.value(), false);
  EXPECT_TRUE(run.record.finished);
  EXPECT_EQ(run.record.collisions, 0u);
  EXPECT_GE(run.record.coverage, 0.95);
  const Disagreement d = compare(run.explorer->grid(), gt.value());
  EXPECT_GT(d.free_cells, 10'000u);
  EXPECT_LE(d.in_obstacles, d.free_cells / 1000) << d.in_obstacles << " of " << d.free_cells;
  EXPECT_LE(d.deepest_m, 0.18) << d.in_obstacles << " of " << d.free_cells;
  expectFrontierMatchesRecomputation(*run.explorer);
  expectFinishedOnlyAfterAPassOverTheDormant(*run.explorer);
}

// With the default noise (range sigma 0.011 r², 0.5% outliers, 2% dropouts) the tolerance is that of the noise:
// at most 0.5% of the free cells lie in obstacles, none deeper than 0.4 m (about 1.5 sigma at 5 m).
TEST(DenseExplorer, noisySensorCorridorFinishesAndItsFreeCellsAreFreeUpToTheNoise) {
  const sim::World world = sim::makeCorridor();
  auto gt = sim::GroundTruth::build(world, explore::defaultRunConfig().ground_truth);
  ASSERT_TRUE(gt.ok());
  const CorridorRun run = exploreCorridor(world, gt.value(), true);
  EXPECT_TRUE(run.record.finished);
  EXPECT_EQ(run.record.collisions, 0u);
  EXPECT_GE(run.record.coverage, 0.95);
  const Disagreement d = compare(run.explorer->grid(), gt.value());
  EXPECT_LE(d.in_obstacles, d.free_cells / 200) << d.in_obstacles << " of " << d.free_cells;
  EXPECT_LE(d.deepest_m, 0.4) << d.in_obstacles << " of " << d.free_cells;
  expectFrontierMatchesRecomputation(*run.explorer);
  expectFinishedOnlyAfterAPassOverTheDormant(*run.explorer);
}

}  // namespace omnitopo::dense
