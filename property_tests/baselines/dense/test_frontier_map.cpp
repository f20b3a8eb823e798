// The dense baseline's frontier flags: dormant cells are left out of clusters until they are woken, and the grid
// counts the cells it has observed.

#include <cmath>

#include <gtest/gtest.h>

#include "omnitopo/baselines/dense/frontier_map.h"
#include "omnitopo/baselines/dense/occupancy_grid.h"

namespace omnitopo::dense {
namespace {

std::size_t cellsIn(const std::vector<FrontierCluster>& clusters) {
  std::size_t n = 0;
  for (const FrontierCluster& c : clusters) n += c.cells.size();
  return n;
}

}  // namespace

TEST(FrontierMap, dormantCellsLeaveTheClustersUntilWoken) {
  // A 4 x 4 x 2 m grid, two misses along a fan of rays from the centre: a free disc whose rim is frontier.
  auto made = OccupancyGrid::create(Box{Vec3(-2, -2, -1), Vec3(2, 2, 1)}, GridConfig{});
  ASSERT_TRUE(made.ok());
  OccupancyGrid grid = std::move(made).value();
  EXPECT_EQ(grid.observedCount(), 0u);
  FrontierMap frontiers(grid);
  for (int pass = 0; pass < 2; ++pass) {
    grid.beginFrame();
    for (int k = 0; k < 360; ++k) {
      const double a = k * 3.14159265358979 / 180.0;
      grid.addFree(Vec3(0.05, 0.05, 0.05), Vec3(0.05 + std::cos(a), 0.05 + std::sin(a), 0.05));
    }
    frontiers.update(grid, grid.endFrame());
  }
  std::size_t observed = 0;
  for (std::size_t i = 0; i < grid.cellCount(); ++i) observed += grid.observed(i) ? 1 : 0;
  EXPECT_EQ(grid.observedCount(), observed);
  ClusterConfig cfg;
  cfg.min_cells = 1;
  const std::vector<FrontierCluster> before = frontiers.clusters(grid, cfg);
  ASSERT_FALSE(before.empty());
  EXPECT_EQ(frontiers.dormantCount(), 0u);
  frontiers.makeDormant(before.front().cells);
  EXPECT_EQ(frontiers.dormantCount(), before.front().cells.size());
  EXPECT_EQ(cellsIn(frontiers.clusters(grid, cfg)), cellsIn(before) - before.front().cells.size());
  EXPECT_EQ(frontiers.wakeAll(), before.front().cells.size());
  EXPECT_EQ(frontiers.dormantCount(), 0u);
  EXPECT_EQ(cellsIn(frontiers.clusters(grid, cfg)), cellsIn(before));
}

}  // namespace omnitopo::dense
