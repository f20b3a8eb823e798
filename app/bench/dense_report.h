#pragma once
// The report.json object and run files of a dense-baseline run: the same keys as a topological run's
// (explore/run_report.h), with the baseline's own counts under "graph".

#include <string>

#include <nlohmann/json.hpp>

#include "omnitopo/app/explore/simulation.h"
#include "omnitopo/baselines/dense/dense_explorer.h"
#include "omnitopo/sim/coverage.h"

namespace omnitopo::bench {

/// report.json of a dense run (method "dense").
nlohmann::json denseReport(const std::string& world, std::uint64_t seed, const explore::RunRecord& rec,
                           const dense::DenseExplorer& explorer);

/// Writes report.json, progress.csv, coverage.png and map.png (observed area, flown path, viewpoints) into dir.
Status writeDenseRunFiles(const std::string& dir, const nlohmann::json& report, const explore::RunRecord& rec,
                          const sim::World& world, const sim::GroundTruth& gt, const sim::CoverageTracker& tracker,
                          const dense::DenseExplorer& explorer);

}  // namespace omnitopo::bench
