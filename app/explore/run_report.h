#pragma once
// The files a run leaves behind: report.json, progress.csv, coverage.png and map.png.

#include <string>

#include <nlohmann/json.hpp>

#include "omnitopo/app/explore/simulation.h"
#include "omnitopo/app/report/top_down_map.h"
#include "omnitopo/planner/explorer.h"
#include "omnitopo/sim/coverage.h"

namespace omnitopo::explore {

/// Statistics of one timing column over a run, milliseconds.
struct TimingSummary {
  double median = 0.0, mean = 0.0, p95 = 0.0, max = 0.0;
};
/// Median, mean, 95th percentile (nearest rank) and maximum; zeros for no samples.
TimingSummary summarise(std::vector<double> values);

/// The keys of report.json every method writes alike: world, method, seed, the run record's outcome (finished,
/// collisions, sim time, path, coverage, volumes, iterations), timing_ms, memory_bytes and the simulator's
/// trajectory figures (max_speed, max_acc, min_clearance_m).
nlohmann::json runRecordReport(const std::string& world, const std::string& method, std::uint64_t seed,
                               const RunRecord& rec);

/// The report.json object of a topological run (keys as issue 4 lists them).
nlohmann::json topoReport(const std::string& world, std::uint64_t seed, const RunRecord& rec,
                          const planner::Explorer& explorer);

/// Writes report.json, progress.csv and coverage.png of a run of `method` into dir (created if missing): the
/// files every method writes alike; each adds its own map.png.
Status writeCommonRunFiles(const std::string& dir, const nlohmann::json& report, const RunRecord& rec,
                           const std::string& world_name, const std::string& method);

/// The ground truth's horizontal slice at height z over the world's bounds: occupied, observed by the run, unknown.
report::OccupancySlice sliceAt(const sim::GroundTruth& gt, const sim::CoverageTracker& tracker, const sim::World& w,
                               double z);

/// Writes report.json, progress.csv, coverage.png and map.png into dir (created if missing).
Status writeRunFiles(const std::string& dir, const nlohmann::json& report, const RunRecord& rec,
                     const sim::World& world, const sim::GroundTruth& gt, const sim::CoverageTracker& tracker,
                     const planner::Explorer& explorer);

}  // namespace omnitopo::explore
