#include "harness/bench/dense_report.h"

#include <cmath>

#include "harness/explore/run_report.h"
#include "harness/report/top_down_map.h"

namespace omnitopo::bench {

namespace {
nlohmann::json timingJson(const std::vector<planner::IterationTiming>& t, double planner::IterationTiming::*field) {
  std::vector<double> v;
  v.reserve(t.size());
  for (const auto& x : t) v.push_back(x.*field);
  const explore::TimingSummary s = explore::summarise(std::move(v));
  return {{"median", s.median}, {"mean", s.mean}, {"p95", s.p95}, {"max", s.max}};
}

report::Point2 xy(const Vec3& p) { return {p.x(), p.y()}; }
}  // namespace

nlohmann::json denseReport(const std::string& world, std::uint64_t seed, const explore::RunRecord& rec,
                           const dense::DenseExplorer& explorer) {
  const dense::DenseStats& st = explorer.stats();
  nlohmann::json j;
  j["world"] = world;
  j["method"] = explorer.name();
  j["seed"] = seed;
  j["finished"] = rec.finished;
  j["timed_out"] = rec.timed_out;
  j["collisions"] = rec.collisions;
  if (rec.first_collision)
    j["first_collision"] = {rec.first_collision->x(), rec.first_collision->y(), rec.first_collision->z()};
  j["sim_time_s"] = rec.sim_time_s;
  j["path_length_m"] = rec.path_length_m;
  j["coverage"] = rec.coverage;
  j["explored_volume_m3"] = rec.explored_volume_m3;
  j["reachable_volume_m3"] = rec.reachable_volume_m3;
  j["iterations"] = rec.iterations;
  j["timing_ms"] = {{"map_update", timingJson(rec.timings, &planner::IterationTiming::map_update_ms)},
                    {"global_path", timingJson(rec.timings, &planner::IterationTiming::global_path_ms)},
                    {"local_traj", timingJson(rec.timings, &planner::IterationTiming::local_traj_ms)},
                    {"total", timingJson(rec.timings, &planner::IterationTiming::total_ms)}};
  j["memory_bytes"] = {{"graph", rec.peak_memory.graph},
                       {"local_grid", rec.peak_memory.local_grid},
                       {"total_map", rec.peak_memory.total()}};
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
  j["trajectory"] = {{"max_speed", rec.max_speed}, {"max_acc", rec.max_acc}, {"min_clearance_m", rec.min_clearance_m}};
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
