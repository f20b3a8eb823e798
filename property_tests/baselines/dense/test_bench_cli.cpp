// `omnitopo bench --quick` and `omnitopo explore --method dense` as a user runs them: exit 0, the files, and
// bench.json / report.json with the keys the issue lists.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "property_tests/cli_run.h"

namespace {

using cli_run::CliRun;

// Runs `omnitopo ARGS` through the shell and captures its standard output and error.
CliRun omnitopo(const std::string& args) { return cli_run::runOmnitopo(args, true); }

const char* kReportKeys[] = {"world",      "method",        "seed",     "finished",           "collisions",
                             "sim_time_s", "path_length_m", "coverage", "explored_volume_m3", "iterations",
                             "timing_ms",  "memory_bytes",  "graph",    "trajectory"};

}  // namespace

TEST(BenchCli, exploreMethodDenseWritesTheSameReport) {
  const auto out = std::filesystem::temp_directory_path() / "omnitopo_bench_cli" / "dense";
  std::filesystem::remove_all(out);
  const CliRun r = omnitopo("explore --world corridor --method dense --max-sim-time 60 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"report.json", "progress.csv", "coverage.png", "map.png"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  std::ifstream in(out / "report.json");
  const auto report = nlohmann::json::parse(in);
  for (const char* key : kReportKeys) EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_EQ(report["method"], "dense");
  EXPECT_EQ(omnitopo("explore --world corridor --method sparse").exit_code, 2);
}

TEST(BenchCli, quickBenchWritesTablesAndEveryRunsReport) {
  const auto out = std::filesystem::temp_directory_path() / "omnitopo_bench_cli" / "quick";
  std::filesystem::remove_all(out);
  const CliRun r = omnitopo("bench --quick --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "bench.md"));
  std::ifstream in(out / "bench.json");
  const auto bench = nlohmann::json::parse(in);
  ASSERT_TRUE(bench.contains("runs") && bench["runs"].is_array());
  ASSERT_TRUE(bench.contains("tables") && bench["tables"].is_object());
  EXPECT_GE(bench["runs"].size(), 4u);
  for (const auto& run : bench["runs"]) {
    for (const char* key : kReportKeys) EXPECT_TRUE(run.contains(key)) << key << " in " << run.dump();
    EXPECT_TRUE(run["method"] == "topo" || run["method"] == "dense");
  }
  for (const char* table : {"memory", "time", "runs", "scaling", "goals", "plots"})
    EXPECT_TRUE(bench["tables"].contains(table)) << table;
  for (const auto& row : bench["tables"]["time"])
    for (const char* key :
         {"map_update_median", "global_path_median", "local_traj_median", "total_median", "total_mean"})
      EXPECT_TRUE(row.contains(key)) << key;
  for (const auto& png : bench["tables"]["plots"]) EXPECT_TRUE(std::filesystem::exists(out / png.get<std::string>()));
}
