#include "omnitopo/app/bench/dense_report.h"

#include <cmath>

#include "omnitopo/app/explore/run_report.h"
#include "omnitopo/app/report/top_down_map.h"

namespace omnitopo::bench {

namespace {
report::Point2 xy(const Vec3& p) { return {p.x(), p.y()}; }
}  // namespace

nlohmann::json denseReport(const std::string& world, std::uint64_t seed, const explore::RunRecord& rec,
                           const dense::DenseExplorer& explorer) {
  const dense::DenseStats& st = explorer.stats();
  nlohmann::json j = explore::runRecordReport(world, explorer.name(), seed, rec);
  const dense::OccupancyGrid& g = explorer.grid();
  j["graph"] = {{"grid_cells", g.cellCount()},
                {"frontier_cells", explorer.frontiers().frontierCount()},
                {"clusters_last_plan", st.last_clusters},
                {"dormant_clusters", st.dormant_clusters},
                {"dormant_no_viewpoint", st.dormant_no_viewpoint},
                {"dormant_unreachable", st.dormant_unreachable},
                {"dormant_not_cleared", st.dormant_not_cleared},
                {"dormant_cells_left", st.dormant_cells_left},
                {"stranded_plans", st.stranded_plans},
                {"wakes", st.wakes},
                {"woken_cells", st.woken_cells},
                {"replans", st.plans},
                {"atsp_calls", st.atsp_calls},
                {"arrivals", st.arrivals},
                {"covered_replans", st.covered_replans},
                {"blocked_stops", st.blocked_stops},
                {"no_start", st.no_start},
                {"retreats", st.retreats}};
  return j;
}

Status writeDenseRunFiles(const std::string& dir, const nlohmann::json& report, const explore::RunRecord& rec,
                          const sim::World& world, const sim::GroundTruth& gt, const sim::CoverageTracker& tracker,
                          const dense::DenseExplorer& explorer) {
  if (Status s = explore::writeCommonRunFiles(dir, report, rec, world.name, "dense"); !s) return s;
  report::TopDownMap map;
  map.title = world.name + ": dense (" + std::to_string(explorer.targets().size()) + " viewpoints flown to, coverage " +
              std::to_string(static_cast<int>(std::lround(100.0 * rec.coverage))) + "%)";
  map.bounds =
      report::Bounds2{{world.bounds.min.x(), world.bounds.min.y()}, {world.bounds.max.x(), world.bounds.max.y()}};
  map.raster = explore::sliceAt(gt, tracker, world, world.start.z());
  for (const Vec3& p : rec.flown) map.trajectory.push_back(xy(p));
  for (const Vec3& p : explorer.targets()) map.waypoints.push_back(xy(p));
  map.start = xy(world.start);
  if (rec.first_collision) map.collisions.push_back(xy(*rec.first_collision));
  return report::drawTopDownMap(map, dir + "/map.png");
}

}  // namespace omnitopo::bench
