#include "omnitopo/app/cli/explore_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "omnitopo/app/bench/method_run.h"
#include "omnitopo/app/cli/bag_commands.h"
#include "omnitopo/app/cli/data_dir.h"
#include "omnitopo/sim/builtin_worlds.h"
#include "omnitopo/sim/world_generator.h"

namespace omnitopo::cli {

namespace {

struct ExploreOptions {
  std::string world = "forest";
  std::string method = "topo";
  std::uint64_t seed = 1;
  std::string out = "out/explore";
  std::string config;
  double max_sim_time = 0.0;
  std::string bag;
  std::string depth;  ///< empty: the config's (ray-cast by default)
  std::string rig;
  double checkpoint_every = 0.0;
  std::string checkpoint;
  std::string resume;
};

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "omnitopo explore: %s\n", what.c_str());
  std::exit(1);
}

void runExplore(const ExploreOptions& o) {
  auto cfg =
      o.config.empty() ? Result<explore::RunConfig>(explore::defaultRunConfig()) : explore::loadRunConfig(o.config);
  if (!cfg.ok()) fail(cfg.error().describe());
  bench::MethodRun run;
  run.world.name_or_path = resolveWorld(o.world);
  run.method = o.method;
  run.seed = o.seed;
  run.config = cfg.value();
  run.out_dir = o.out;
  if (o.max_sim_time > 0.0) run.config.sim.max_sim_time_s = o.max_sim_time;
  run.checkpoint_every_s = o.checkpoint_every;
  run.checkpoint_path = o.checkpoint;
  run.resume_path = o.resume;
  if (!o.bag.empty() && (o.checkpoint_every > 0.0 || !o.resume.empty()))
    fail("--bag cannot be combined with --checkpoint-every or --resume (a bag cannot be continued)");
  if (!o.checkpoint.empty() && o.checkpoint_every <= 0.0) fail("--checkpoint needs --checkpoint-every");
  explore::DepthConfig& depth = run.config.depth;
  if (!o.depth.empty()) depth.source = o.depth == "stereo" ? explore::DepthKind::Stereo : explore::DepthKind::Raycast;
  if (!o.rig.empty()) depth.stereo.rig = o.rig;
  if (depth.source == explore::DepthKind::Stereo && depth.stereo.rig.empty())
    depth.stereo.rig = dataDir() + "/fisheye/omninxt/fisheye_cams.yaml";

  const bool tty = isatty(fileno(stderr));
  double last_print = -1e9;
  auto progress = [&](double t, double coverage) {
    if (!tty || t - last_print < 1.0) return;
    last_print = t;
    const int width = 30, filled = static_cast<int>(coverage * width);
    std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  t = %6.1f s  ", filled, "##############################", width - filled,
                 "", 100.0 * coverage, t);
  };
  auto report = o.bag.empty() ? bench::runMethod(run, progress) : runExploreToBag(run, o.bag, progress);
  if (tty) std::fprintf(stderr, "\n");
  if (!report.ok()) fail(report.error().describe());
  const nlohmann::json& r = report.value();
  std::printf(
      "%s (%s): %s, coverage %.1f%%, sim time %.1f s, path %.1f m, collisions %zu, median %.3f ms/iteration -> %s\n",
      r["world"].get<std::string>().c_str(), o.method.c_str(), r["finished"].get<bool>() ? "finished" : "not finished",
      100.0 * r["coverage"].get<double>(), r["sim_time_s"].get<double>(), r["path_length_m"].get<double>(),
      r["collisions"].get<std::size_t>(), r["timing_ms"]["total"]["median"].get<double>(), o.out.c_str());
}

}  // namespace

void registerExploreCommands(CLI::App& app) {
  auto opts = std::make_shared<ExploreOptions>();
  CLI::App* ex = app.add_subcommand("explore", "fly a simulated UAV through a world until no frontier is left");
  ex->add_option("--world", opts->world,
                 "a built-in world, a world of the data folder, a generated world gen:KIND[:seed=N,key=value,...] "
                 "(see `omnitopo worlds`) or a world YAML file")
      ->capture_default_str();
  ex->add_option("--method", opts->method, "topo (the topological explorer) or dense (the dense-grid baseline)")
      ->check(CLI::IsMember({"topo", "dense"}))
      ->capture_default_str();
  ex->add_option("--seed", opts->seed, "seed of the sensor noise, the built-in world and the ATSP")
      ->capture_default_str();
  ex->add_option("--out", opts->out, "output directory: report.json, progress.csv, coverage.png, map.png")
      ->capture_default_str();
  ex->add_option("--config", opts->config, "a run config YAML (sections sim, sensor, vehicle, explorer, ...)");
  ex->add_option("--max-sim-time", opts->max_sim_time, "stop after this many simulated seconds")
      ->check(CLI::PositiveNumber);
  ex->add_option("--bag", opts->bag,
                 "also write the run as a ROS bag (odometry, clouds, tf, setpoints, trajectory, markers; topo only)");
  ex->add_option("--depth", opts->depth,
                 "raycast (the sensor's rays with range noise) or stereo (rendered fisheye images through the "
                 "perception pipeline); default: the config's, raycast")
      ->check(CLI::IsMember({"raycast", "stereo"}));
  ex->add_option("--rig", opts->rig,
                 "calibration of the stereo rig (Kalibr camchain or ITBT config); default: the data folder's "
                 "OmniNxt camchain");
  ex->add_option("--checkpoint-every", opts->checkpoint_every,
                 "write the whole exploration state every S simulated seconds (topo, ray-cast depth)")
      ->check(CLI::PositiveNumber);
  ex->add_option("--checkpoint", opts->checkpoint,
                 "the checkpoint file (written atomically); default: checkpoint.bin in the --out folder");
  ex->add_option("--resume", opts->resume,
                 "continue the run saved in this checkpoint; --world, --config, --seed and --max-sim-time must be "
                 "the ones it was written with");
  ex->callback([opts] { runExplore(*opts); });

  CLI::App* worlds = app.add_subcommand("worlds", "list the built-in worlds and the data folder's worlds");
  worlds->callback([] {
    for (const std::string& name : sim::builtinWorldNames())
      std::printf("%-14s %s\n", name.c_str(), sim::builtinWorldDescription(name).c_str());
    for (const std::string& name : dataWorldNames())
      std::printf("%-14s %s/worlds/%s.yaml\n", name.c_str(), dataDir().c_str(), name.c_str());
    const std::vector<std::string> kinds = sim::generatedKindNames();
    for (std::size_t k = 0; k < kinds.size(); ++k)
      std::printf("%-14s %s\n", ("gen:" + kinds[k]).c_str(),
                  sim::generatedKindDescription(static_cast<sim::GeneratedKind>(k)).c_str());
  });
}

}  // namespace omnitopo::cli
