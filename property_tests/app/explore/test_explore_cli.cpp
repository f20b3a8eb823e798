// `omnitopo explore` on bad input, as a user meets it: a non-zero exit and a message naming file, line, field.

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

std::string writeFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "omnitopo_explore_cli";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

const std::string kRoom = "name: room\nbounds: {min: [0, 0, 0], max: [6, 4, 2]}\n";

void expectRefused(const std::string& args, const std::string& needle) {
  const CliRun r = omnitopo(args);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.output;
}

}  // namespace

// spec: SIM-1
TEST(ExploreCli, badWorldFilesAreClearErrors) {
  expectRefused("explore --world " + writeFile("malformed.yaml", kRoom + "start: [1, 1\n"), "malformed.yaml:");
  expectRefused("explore --world " + writeFile("unknown.yaml", kRoom + "start: [1, 1, 1]\ncolour: red\n"), "colour");
  expectRefused("explore --world " + writeFile("nomap.yaml", kRoom + "start: [1, 1, 1]\nmap: {file: nothing.pcd}\n"),
                "nothing.pcd");
  expectRefused("explore --world " + writeFile("outside.yaml", kRoom + "start: [9, 1, 1]\n"), "start");
  expectRefused(
      "explore --world " +
          writeFile("inside.yaml",
                    kRoom + "start: [2, 2, 1]\nobstacles:\n  - box: {min: [1.5, 1.5, 0], max: [2.5, 2.5, 2]}\n"),
      "start");
  expectRefused(
      "explore --world " +
          writeFile("inverted.yaml", "name: room\nbounds: {min: [6, 0, 0], max: [0, 4, 2]}\nstart: [1, 1, 1]\n"),
      "bounds");
  expectRefused("explore --world /nonexistent/world.yaml", "world.yaml");
  expectRefused("explore --world atlantis", "atlantis");
}

// spec: EXPL-5
TEST(ExploreCli, badConfigIsAClearErrorAndAGoodRunWritesItsFiles) {
  expectRefused("explore --world corridor --config " + writeFile("bad.yaml", "explorer:\n  speed: 3\n"),
                "bad.yaml:2: explorer.speed");
  const auto out = std::filesystem::temp_directory_path() / "omnitopo_explore_cli" / "run";
  const CliRun ok = omnitopo("explore --world corridor --max-sim-time 60 --out " + out.string());
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  for (const char* f : {"report.json", "progress.csv", "coverage.png", "map.png"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  std::ifstream in(out / "report.json");
  const auto report = nlohmann::json::parse(in);
  for (const char* key :
       {"world", "method", "seed", "finished", "collisions", "sim_time_s", "path_length_m", "coverage",
        "explored_volume_m3", "iterations", "timing_ms", "memory_bytes", "graph", "trajectory"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_EQ(report["method"], "topo");
}

// spec: EXPL-9
TEST(ExploreCli, configPrintListsEveryKeyAndReadsBack) {
  const CliRun printed = omnitopo("config --print");
  ASSERT_EQ(printed.exit_code, 0) << printed.output;
  for (const char* key : {"vehicle:", "  v_max: 2  # [m/s]", "explorer:", "    descriptor:", "      min_support: 2",
                          "    front_end:", "dense:"})
    EXPECT_NE(printed.output.find(key), std::string::npos) << key;
  // The printed defaults are a config: resolved over the defaults they print the same again.
  const CliRun again = omnitopo("config --config " + writeFile("printed.yaml", printed.output));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output, printed.output);
  const CliRun json = omnitopo("config --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  EXPECT_EQ(nlohmann::json::parse(json.output)["vehicle"]["a_max"], 2.0);
  expectRefused("config --config " + writeFile("moved.yaml", "explorer:\n  v_max: 2.2\n"),
                "moved.yaml:2: explorer.v_max");
}

// spec: CKPT-3 CKPT-1
TEST(ExploreCli, aRunResumedFromItsCheckpointFileWritesTheSameReport) {
  const auto dir = std::filesystem::temp_directory_path() / "omnitopo_explore_cli_ckpt";
  std::filesystem::remove_all(dir);
  const std::string world = " --world gen:maze:seed=3,cells_x=3,cells_y=2,cell=2 --max-sim-time 6";
  const std::string whole = (dir / "whole").string(), part = (dir / "part").string(), rest = (dir / "rest").string();
  const CliRun a = omnitopo("explore" + world + " --out " + whole);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  // The checkpoint of 4 s in, from a run that took checkpoints every 2 s until it stopped at 4.05 s.
  const CliRun b = omnitopo("explore --world gen:maze:seed=3,cells_x=3,cells_y=2,cell=2 --max-sim-time 4.05 --out " +
                            part + " --checkpoint-every 2");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  ASSERT_TRUE(std::filesystem::exists(part + "/checkpoint.bin"));
  EXPECT_FALSE(std::filesystem::exists(part + "/checkpoint.bin.tmp"));
  // Another --max-sim-time is another run config: refused by name.
  expectRefused("explore" + world + " --out " + rest + " --resume " + part + "/checkpoint.bin",
                "checkpoint config: written with another run config");
  // Written with the whole run's config: resumed, it ends with the whole run's report.
  const std::string ckpt = (dir / "at4.ckpt").string();
  const CliRun c = omnitopo("explore" + world + " --out " + part + " --checkpoint-every 4 --checkpoint " + ckpt);
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const CliRun d = omnitopo("explore" + world + " --out " + rest + " --resume " + ckpt);
  ASSERT_EQ(d.exit_code, 0) << d.output;
  EXPECT_NE(d.output.find("resumed from " + ckpt + " at sim time 4.0 s"), std::string::npos) << d.output;
  auto report = [](const std::string& out) {
    nlohmann::json j = nlohmann::json::parse(std::ifstream(out + "/report.json"));
    j.erase("timing_ms");
    return j;
  };
  EXPECT_EQ(report(whole), report(rest));
  // A damaged file is refused by name, and the run does not start.
  std::string bytes;
  {
    std::ifstream in(ckpt, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  bytes[bytes.size() / 2] ^= 0x10;
  const std::string bad = (dir / "bad.ckpt").string();
  std::ofstream(bad, std::ios::binary) << bytes;
  expectRefused("explore" + world + " --out " + rest + " --resume " + bad, "checksum mismatch");
  std::ofstream(bad, std::ios::binary) << bytes.substr(0, 100);
  expectRefused("explore" + world + " --out " + rest + " --resume " + bad, "truncated at byte 100");
  expectRefused("explore" + world + " --method dense --out " + rest + " --checkpoint-every 1",
                "checkpoints are made of the topological explorer only");
  std::filesystem::remove_all(dir);
}
