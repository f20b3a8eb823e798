// The `omnitopo` binary run as a user runs it: exit codes and what it prints.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "property_tests/cli_run.h"

namespace {

using cli_run::CliRun;

// Runs `omnitopo ARGS` through the shell and captures its standard output.
CliRun omnitopo(const std::string& args) { return cli_run::runOmnitopo(args, false); }

TEST(Demo, JsonParsesAndHasCandidates) {
  const CliRun r = omnitopo("demo --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);  // throws (and fails the test) on bad JSON
  const auto& d = j.at("descriptor");
  ASSERT_EQ(d.at("sectors").get<int>(), 180);
  ASSERT_EQ(d.at("ranges").size(), 180u);
  for (const auto& x : d.at("ranges")) {
    EXPECT_GT(x.get<double>(), 0.0);
    EXPECT_LE(x.get<double>(), d.at("d_max").get<double>());
  }
  const auto& st = d.at("stats");
  EXPECT_EQ(st.at("binned").get<std::size_t>() + st.at("non_finite").get<std::size_t>() +
                st.at("out_of_height").get<std::size_t>() + st.at("out_of_range").get<std::size_t>() +
                st.at("too_close").get<std::size_t>(),
            j.at("scan").at("points").get<std::size_t>());
  EXPECT_GT(st.at("non_finite").get<std::size_t>(), 0u) << "the scan has sensor dropouts, which must be counted";
  EXPECT_FALSE(j.at("intervals").empty());
  EXPECT_FALSE(j.at("candidates").at("default").at("candidates").empty());
  EXPECT_FALSE(j.at("candidates").at("paper_literal").at("candidates").empty());
  const auto& g = j.at("graph");
  EXPECT_EQ(g.at("waypoints").get<std::size_t>(), 1u);
  EXPECT_GT(g.at("frontiers").get<std::size_t>(), 0u);
  EXPECT_EQ(g.at("nodes").get<std::size_t>(), g.at("node_list").size());
  EXPECT_GT(g.at("bytes").get<std::size_t>(), 0u);
}

TEST(Demo, TextExitsZero) {
  const CliRun r = omnitopo("demo");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("descriptor: 180 sectors"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("topological graph after addStart"), std::string::npos) << r.output;
}

TEST(Demo, UnknownOptionExitsTwo) { EXPECT_EQ(omnitopo("demo --no-such-option 2>/dev/null").exit_code, 2); }

TEST(Atsp, Br17HasOptimalLength39) {
  const std::filesystem::path file = std::filesystem::path(OMNITOPO_DATA_DIR) / "tsplib" / "br17.atsp";
  ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing: configure with -DOMNITOPO_DATA_DIR=";
  const CliRun r = omnitopo("atsp '" + file.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j.at("length").get<double>(), 39.0) << r.output;
}

}  // namespace
