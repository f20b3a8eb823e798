#pragma once
// The files a run leaves behind: report.json, progress.csv, coverage.png and map.png.

#include <string>

#include <nlohmann/json.hpp>

#include "harness/explore/simulation.h"
#include "harness/sim/coverage.h"
#include "planner/explorer.h"

namespace omnitopo::explore {

/// Statistics of one timing column over a run, milliseconds.
struct TimingSummary {
  double median = 0.0, mean = 0.0, p95 = 0.0, max = 0.0;
};
/// Median, mean, 95th percentile (nearest rank) and maximum; zeros for no samples.
TimingSummary summarise(std::vector<double> values);

/// The report.json object of a topological run (keys as issue 4 lists them).
nlohmann::json topoReport(const std::string& world, std::uint64_t seed, const RunRecord& rec,
                          const planner::Explorer& explorer);

/// Writes report.json, progress.csv, coverage.png and map.png into dir (created if missing).
Status writeRunFiles(const std::string& dir, const nlohmann::json& report, const RunRecord& rec,
                     const sim::World& world, const sim::GroundTruth& gt, const sim::CoverageTracker& tracker,
                     const planner::Explorer& explorer);

}  // namespace omnitopo::explore
