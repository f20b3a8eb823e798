#pragma once
// The figures of a bench run, computed from the runs' report.json objects: memory (Table I), time per
// iteration (Table II), per-run outcomes, tunnel-length scaling and the goals; as JSON and Markdown.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "omnitopo/core/result.h"

namespace omnitopo::bench {

/// What one child run left behind.
struct RunOutcome {
  std::string scenario;
  std::string method;
  std::uint64_t seed = 1;
  double tunnel_length_m = 0.0;
  bool ok = false;
  std::string error;                            ///< why not ok
  nlohmann::json report;                        ///< its report.json (when ok)
  std::vector<std::array<double, 3>> progress;  ///< sim time s, coverage [0, 1], explored volume m³
  long peak_rss_kb = 0;                         ///< the child's ru_maxrss
  double wall_s = 0.0;
};

/// The "tables" object of bench.json. sim_rss_kb: per scenario, the peak RSS of a child that built only the
/// simulator (world, ground truth, coverage sets), so that a run's RSS minus it is the policy's share.
nlohmann::json benchTables(const std::vector<RunOutcome>& runs, const std::map<std::string, long>& sim_rss_kb);

/// bench.md from the tables and a header (machine, date, mode).
std::string benchMarkdown(const nlohmann::json& tables, const nlohmann::json& header);

/// Coverage and explored volume over time per scenario, both methods, one PNG each in dir; returns file names.
Result<std::vector<std::string>> benchPlots(const std::vector<RunOutcome>& runs, const std::string& dir);

}  // namespace omnitopo::bench
