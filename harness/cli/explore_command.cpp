#include "harness/cli/explore_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "harness/explore/run_report.h"
#include "harness/explore/simulation.h"
#include "harness/sim/builtin_worlds.h"
#include "harness/sim/world_yaml.h"

namespace omnitopo::cli {

namespace {

struct ExploreOptions {
  std::string world = "forest";
  std::uint64_t seed = 1;
  std::string out = "out/explore";
  std::string config;
  double max_sim_time = 0.0;
};

bool looksLikeFile(const std::string& s) {
  return s.find('/') != std::string::npos || (s.size() > 5 && s.substr(s.size() - 5) == ".yaml");
}

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "omnitopo explore: %s\n", what.c_str());
  std::exit(1);
}

void runExplore(const ExploreOptions& o) {
  auto cfg = o.config.empty() ? Result<explore::RunConfig>(explore::defaultRunConfig()) : explore::loadRunConfig(o.config);
  if (!cfg.ok()) fail(cfg.error().describe());
  explore::RunConfig rc = cfg.value();
  rc.setSeed(o.seed);
  if (o.max_sim_time > 0.0) rc.sim.max_sim_time_s = o.max_sim_time;
  if (Status s = rc.validate(); !s) fail(s.error().describe());

  sim::WorldLoadConfig load;
  load.vehicle_radius = rc.vehicle.radius;
  auto world = looksLikeFile(o.world) ? sim::loadWorld(o.world, load) : sim::makeBuiltinWorld(o.world, o.seed);
  if (!world.ok()) fail(world.error().describe());
  auto gt = sim::GroundTruth::build(world.value(), rc.ground_truth);
  if (!gt.ok()) fail(gt.error().describe());
  if (Status s = sim::checkStartClear(world.value(), rc.vehicle.radius); !s) fail(s.error().describe());
  auto reachable = sim::computeReachable(gt.value(), world.value().start, rc.vehicle.radius);
  if (!reachable.ok()) fail(reachable.error().describe());
  sim::CoverageTracker tracker(gt.value(), std::move(reachable).value());

  planner::ExplorerConfig ex = rc.explorer;
  ex.graph.bounds = Box{world.value().bounds.min, world.value().bounds.max};
  auto explorer = planner::Explorer::create(ex, steadySeconds);
  if (!explorer.ok()) fail(explorer.error().describe());
  planner::Explorer& policy = explorer.value();

  const bool tty = isatty(fileno(stderr));
  double last_print = -1e9;
  auto progress = [&](double t, double coverage) {
    if (!tty || t - last_print < 1.0) return;
    last_print = t;
    const int width = 30, filled = static_cast<int>(coverage * width);
    std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  t = %6.1f s  nodes %zu  ", filled, "##############################",
                 width - filled, "", 100.0 * coverage, t, policy.graph().nodeCount());
  };
  auto counts = [&] { return std::make_pair(policy.graph().waypointCount(), policy.graph().frontierCount()); };
  auto rec = explore::simulate(world.value(), gt.value(), tracker, policy, rc, counts, progress);
  if (tty) std::fprintf(stderr, "\n");
  if (!rec.ok()) fail(rec.error().describe());
  const auto report = explore::topoReport(world.value().name, o.seed, rec.value(), policy);
  if (Status s = explore::writeRunFiles(o.out, report, rec.value(), world.value(), gt.value(), tracker, policy); !s)
    fail(s.error().describe());
  std::printf("%s: %s, coverage %.1f%%, sim time %.1f s, path %.1f m, collisions %zu, median %.3f ms/iteration -> %s\n",
              world.value().name.c_str(), rec.value().finished ? "finished" : "not finished",
              100.0 * rec.value().coverage, rec.value().sim_time_s, rec.value().path_length_m, rec.value().collisions,
              report["timing_ms"]["total"]["median"].get<double>(), o.out.c_str());
}

}  // namespace

void registerExploreCommands(CLI::App& app) {
  auto opts = std::make_shared<ExploreOptions>();
  CLI::App* ex = app.add_subcommand("explore", "fly a simulated UAV through a world until no frontier is left");
  ex->add_option("--world", opts->world, "a built-in world (see `omnitopo worlds`) or a world YAML file")
      ->capture_default_str();
  ex->add_option("--seed", opts->seed, "seed of the sensor noise, the built-in world and the ATSP")->capture_default_str();
  ex->add_option("--out", opts->out, "output directory: report.json, progress.csv, coverage.png, map.png")
      ->capture_default_str();
  ex->add_option("--config", opts->config, "a run config YAML (sections sim, sensor, vehicle, explorer, ...)");
  ex->add_option("--max-sim-time", opts->max_sim_time, "stop after this many simulated seconds")
      ->check(CLI::PositiveNumber);
  ex->callback([opts] { runExplore(*opts); });

  CLI::App* worlds = app.add_subcommand("worlds", "list the built-in worlds");
  worlds->callback([] {
    for (const std::string& name : sim::builtinWorldNames())
      std::printf("%-10s %s\n", name.c_str(), sim::builtinWorldDescription(name).c_str());
  });
}

}  // namespace omnitopo::cli
