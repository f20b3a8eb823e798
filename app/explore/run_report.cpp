#include "omnitopo/app/explore/run_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "omnitopo/app/report/line_plot.h"
#include "omnitopo/app/report/top_down_map.h"

namespace omnitopo::explore {

TimingSummary summarise(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  TimingSummary s;
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(n);
  s.p95 = v[std::min(n - 1, static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n))) - 1)];
  s.max = v.back();
  return s;
}

namespace {
nlohmann::json timingJson(const std::vector<planner::IterationTiming>& t, double planner::IterationTiming::*field) {
  std::vector<double> v;
  v.reserve(t.size());
  for (const auto& x : t) v.push_back(x.*field);
  const TimingSummary s = summarise(std::move(v));
  return {{"median", s.median}, {"mean", s.mean}, {"p95", s.p95}, {"max", s.max}};
}
}  // namespace

nlohmann::json runRecordReport(const std::string& world, const std::string& method, std::uint64_t seed,
                               const RunRecord& rec) {
  nlohmann::json j;
  j["world"] = world;
  j["method"] = method;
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
  j["trajectory"] = {{"max_speed", rec.max_speed}, {"max_acc", rec.max_acc}, {"min_clearance_m", rec.min_clearance_m}};
  if (rec.depth.frames > 0) {
    const double n = static_cast<double>(rec.depth.frames);
    const perception::PixelCounts& c = rec.depth.counts;
    const double px = static_cast<double>(std::max<std::size_t>(1, c.total()));
    j["stereo_depth"] = {{"frames", rec.depth.frames},
                         {"render_ms_per_frame", 1e3 * rec.depth.render_s / n},
                         {"pipeline_ms_per_frame", 1e3 * rec.depth.pipeline_s / n},
                         {"points_per_frame", rec.depth.points / n},
                         {"pixel_fractions",
                          {{"outside_view", double(c.outside_view) / px},
                           {"no_match", double(c.no_match) / px},
                           {"left_right", double(c.left_right) / px},
                           {"low_texture", double(c.low_texture) / px},
                           {"out_of_range", double(c.out_of_range) / px},
                           {"kept", double(c.kept) / px}}}};
  }
  return j;
}

nlohmann::json topoReport(const std::string& world, std::uint64_t seed, const RunRecord& rec,
                          const planner::Explorer& explorer) {
  const TopoGraph& g = explorer.graph();
  const planner::ExplorerStats& st = explorer.stats();
  nlohmann::json j = runRecordReport(world, explorer.name(), seed, rec);
  j["graph"] = {{"waypoints", g.waypointCount()},
                {"frontiers", g.frontierCount()},
                {"edges", g.edgeCount()},
                {"removed_by_correction", st.removed_by_correction},
                {"correction_visits", st.correction_visits},
                {"unreachable_removed", st.unreachable_removed},
                {"opening_checks", st.opening_checks},
                {"openings_found", st.openings_found},
                {"reopened", st.reopened},
                {"visits", st.visits},
                {"visit_waits", st.visit_waits},
                {"visit_steps", st.visit_steps},
                {"replans", st.replans},
                {"atsp_calls", st.atsp_calls},
                {"blocked_stops", st.blocked_stops},
                {"blocked_edges", st.blocked_edges},
                {"blocked_visits", st.blocked_visits},
                {"nodes_flown_through", st.nodes_flown_through}};
  const bool optimised = explorer.config().local_motion == planner::LocalMotion::Optimised;
  j["trajectory"]["local_motion"] = optimised ? "optimised" : "follower";
  if (optimised) {
    // What the certificates of the flown trajectories showed (the figures above are measured by the simulator).
    const double clearance = std::isfinite(st.certified_min_clearance_m) ? st.certified_min_clearance_m : -1.0;
    j["trajectory"]["backend"] = trajopt::backendName(explorer.config().local.backend);
    j["trajectory"]["certified"] = {
        {"max_speed", st.certified_max_speed}, {"max_acc", st.certified_max_acc}, {"min_clearance_m", clearance}};
    j["trajectory"]["local_plans"] = st.local_plans;
    j["trajectory"]["local_replans"] = st.local_replans;
    j["trajectory"]["optimiser_failures"] = st.optimiser_failures;
    j["trajectory"]["fallbacks"] = {
        {"follower", st.fallback_follower}, {"stop", st.fallback_stop}, {"escape", st.fallback_escape}};
    j["trajectory"]["rrt_uses"] = st.rrt_uses;
    // Commands flown without a passing certificate: the Stop and Escape fallbacks (their certificate as it is) and
    // the explorer's straight brakes to visit where the vehicle rests (node correction, a block at the target).
    j["trajectory"]["uncertified"] = {
        {"stop", st.fallback_stop}, {"escape", st.fallback_escape}, {"brakes_to_visit", st.brakes_to_visit}};
  }
  return j;
}

namespace {
report::Point2 xy(const Vec3& p) { return {p.x(), p.y()}; }
}  // namespace

report::OccupancySlice sliceAt(const sim::GroundTruth& gt, const sim::CoverageTracker& tracker, const sim::World& w,
                               double z) {
  report::OccupancySlice s;
  s.resolution_m = gt.resolution();
  s.origin = {w.bounds.min.x(), w.bounds.min.y()};
  s.width = static_cast<int>(std::ceil((w.bounds.max.x() - w.bounds.min.x()) / s.resolution_m));
  s.height = static_cast<int>(std::ceil((w.bounds.max.y() - w.bounds.min.y()) / s.resolution_m));
  s.cells.assign(static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height), report::cell::kUnknown);
  for (int iy = 0; iy < s.height; ++iy)
    for (int ix = 0; ix < s.width; ++ix) {
      const Vec3 p(s.origin.x + (ix + 0.5) * s.resolution_m, s.origin.y + (iy + 0.5) * s.resolution_m, z);
      const sim::Cell c = gt.cellOf(p);
      std::uint8_t v = report::cell::kUnknown;
      if (gt.occupied(c))
        v = report::cell::kOccupied;
      else if (gt.inGrid(c) && tracker.observed().test(gt.index(c)))
        v = report::cell::kObserved;
      s.cells[static_cast<std::size_t>(iy) * static_cast<std::size_t>(s.width) + static_cast<std::size_t>(ix)] = v;
    }
  return s;
}

Status writeCommonRunFiles(const std::string& dir, const nlohmann::json& report, const RunRecord& rec,
                           const std::string& world_name, const std::string& method) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create the output directory: " + ec.message(), dir};
  {
    std::ofstream out(dir + "/report.json");
    if (!out) return Error{"cannot write", dir + "/report.json"};
    out << report.dump(2) << "\n";
  }
  {
    std::ofstream out(dir + "/progress.csv");
    if (!out) return Error{"cannot write", dir + "/progress.csv"};
    out << "sim_time_s,coverage,explored_volume_m3,path_length_m,waypoints,frontiers\n";
    for (const ProgressRow& r : rec.progress)
      out << r.sim_time_s << "," << r.coverage << "," << r.explored_volume_m3 << "," << r.path_length_m << ","
          << r.waypoints << "," << r.frontiers << "\n";
  }
  report::LinePlot plot;
  plot.title = world_name + ": coverage over time (" + method + ")";
  plot.x_label = "sim time [s]";
  plot.y_label = "coverage [%]";
  plot.y_range = report::AxisRange{0.0, 100.0};
  report::Series cov;
  cov.name = method;
  for (const ProgressRow& r : rec.progress) {
    cov.x.push_back(r.sim_time_s);
    cov.y.push_back(100.0 * r.coverage);
  }
  if (cov.x.size() < 2) {
    cov.x.push_back(rec.sim_time_s + 1.0);
    cov.y.push_back(100.0 * rec.coverage);
  }
  plot.series.push_back(cov);
  return report::plotSeries(plot, dir + "/coverage.png");
}

Status writeRunFiles(const std::string& dir, const nlohmann::json& report, const RunRecord& rec,
                     const sim::World& world, const sim::GroundTruth& gt, const sim::CoverageTracker& tracker,
                     const planner::Explorer& explorer) {
  if (Status s = writeCommonRunFiles(dir, report, rec, world.name, explorer.name()); !s) return s;
  report::TopDownMap map;
  map.title = world.name + ": " + explorer.name() + " (" + std::to_string(explorer.graph().waypointCount()) +
              " waypoints, coverage " + std::to_string(static_cast<int>(std::lround(100.0 * rec.coverage))) + "%)";
  map.bounds =
      report::Bounds2{{world.bounds.min.x(), world.bounds.min.y()}, {world.bounds.max.x(), world.bounds.max.y()}};
  map.raster = sliceAt(gt, tracker, world, world.start.z());
  for (const Vec3& p : rec.flown) map.trajectory.push_back(xy(p));
  const TopoGraph& g = explorer.graph();
  for (NodeId id : g.nodeIds()) {
    const Node& n = *g.find(id);
    (n.type == NodeType::Waypoint ? map.waypoints : map.frontiers).push_back(xy(n.position_W));
    for (const Edge& e : n.adjacent)
      if (e.to > id) map.edges.push_back({xy(n.position_W), xy(g.find(e.to)->position_W)});
  }
  for (const Vec3& p : g.removedPositions()) map.removed.push_back(xy(p));
  map.start = xy(world.start);
  if (rec.first_collision) map.collisions.push_back(xy(*rec.first_collision));
  return report::drawTopDownMap(map, dir + "/map.png");
}

}  // namespace omnitopo::explore
