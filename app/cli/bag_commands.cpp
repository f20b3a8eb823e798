#include "omnitopo/app/cli/bag_commands.h"

#include <cstdio>
#include <memory>
#include <optional>

#include "omnitopo/app/cli/data_dir.h"
#include "omnitopo/app/explore/run_report.h"
#include "omnitopo/core/descriptor.h"
#include "omnitopo/harness/clock.h"
#include "omnitopo/harness/ros/bag_files.h"
#include "omnitopo/sim/sensor.h"
#include "omnitopo/sim/world_source.h"

namespace omnitopo::cli {

namespace {
[[noreturn]] void fail(const char* cmd, const std::string& what) {
  std::fprintf(stderr, "omnitopo %s: %s\n", cmd, what.c_str());
  std::exit(1);
}

harness::SceneFn sceneOf(const planner::Explorer& e) {
  const DescriptorConfig dcfg = e.config().graph.descriptor;
  const planner::LocalGridConfig grid = e.config().local.grid;
  return [&e, dcfg, grid](const Frame& f, harness::MarkerScene& s) {
    harness::addGraph(s, e.graph());
    if (auto d = makeDescriptor(f.points_B, f.T_W_B.linear(), dcfg); d.ok()) harness::addFan(s, d.value().descriptor);
    harness::addLocalGrid(s, grid, f);
  };
}

// Replay's sink: the flown path is the recorded one; coverage, when a world is given, is what the sensor's
// noise-free rays from the recorded poses pass through (the simulator's scoring, applied to the bag's poses).
class ReplayRecord final : public harness::CommandSink {
 public:
  ReplayRecord(explore::RunRecord& rec, const explore::RunConfig& rc, sim::CoverageTracker* tracker,
               const planner::Explorer& e)
      : rec_(rec), rc_(rc), tracker_(tracker), explorer_(e), dirs_(sim::rayDirections(rc.sensor)) {}
  harness::SinkVerdict send(const Frame& frame, const planner::Step&) override {
    if (tracker_) tracker_->observeRays(frame.T_W_B, dirs_, rc_.sensor.d_max);
    const Vec3 p = frame.T_W_B.translation();
    if (!rec_.flown.empty()) rec_.path_length_m += (p - rec_.flown.back()).norm();
    if (!t0_) t0_ = frame.stamp_s;
    rec_.sim_time_s = frame.stamp_s - *t0_;
    rec_.flown.push_back(p);
    if (rec_.sim_time_s >= next_progress_) {
      addProgress();
      next_progress_ += rc_.sim.progress_period_s;
    }
    return harness::SinkVerdict::Continue;
  }
  void addProgress() {
    explore::ProgressRow row{
        rec_.sim_time_s,    tracker_ ? tracker_->coverage() : 0.0, tracker_ ? tracker_->exploredVolumeM3() : 0.0,
        rec_.path_length_m, explorer_.graph().waypointCount(),     explorer_.graph().frontierCount()};
    rec_.progress.push_back(row);
  }

 private:
  explore::RunRecord& rec_;
  const explore::RunConfig& rc_;
  sim::CoverageTracker* tracker_;
  const planner::Explorer& explorer_;
  std::vector<Vec3> dirs_;
  std::optional<double> t0_;
  double next_progress_ = 0.0;
};

struct ReplayOptions {
  std::string bag;
  std::string out = "out/replay";
  std::string config;
  std::string world;
  std::uint64_t seed = 1;
  harness::EdgeConfig edge;
};

void runReplay(ReplayOptions o) {
  auto rc =
      o.config.empty() ? Result<explore::RunConfig>(explore::defaultRunConfig()) : explore::loadRunConfig(o.config);
  if (!rc.ok()) fail("replay", rc.error().describe());
  explore::RunConfig cfg = rc.value();
  cfg.setSeed(o.seed);
  std::unique_ptr<bench::ScoredWorld> scored;
  planner::ExplorerConfig ex = cfg.explorer;
  if (!o.world.empty()) {
    bench::WorldSpec spec;
    spec.name_or_path = resolveWorld(o.world);
    auto s = bench::buildScoredWorld(spec, o.seed, cfg);
    if (!s.ok()) fail("replay", s.error().describe());
    scored = std::move(s).value();
    ex.graph.bounds = Box{scored->world.bounds.min, scored->world.bounds.max};
  }
  auto source = harness::BagFrames::open(o.bag, o.edge);
  if (!source.ok()) fail("replay", source.error().describe());
  auto explorer = planner::Explorer::create(ex, cfg.vehicle, harness::steadySeconds);
  if (!explorer.ok()) fail("replay", explorer.error().describe());
  planner::Explorer& policy = explorer.value();
  explore::RunRecord rec;
  ReplayRecord sink(rec, cfg, scored ? &*scored->tracker : nullptr, policy);
  auto loop = harness::runExplorationLoop(*source.value(), policy, sink);
  if (!loop.ok()) fail("replay", loop.error().describe());
  rec.finished = loop.value().finished;
  rec.iterations = loop.value().iterations;
  rec.timings = loop.value().timings;
  rec.peak_memory = loop.value().peak_memory;
  if (scored) {
    rec.coverage = scored->tracker->coverage();
    rec.explored_volume_m3 = scored->tracker->exploredVolumeM3();
    rec.reachable_volume_m3 = scored->tracker->reachableVolumeM3();
  }
  sink.addProgress();
  const std::string name = scored ? scored->world.name : o.bag;
  nlohmann::json report = explore::topoReport(name, o.seed, rec, policy);
  // What a bag cannot say: the flown motion is the recorder's, not the planner's, and collisions are unknown.
  report.erase("collisions");
  report["trajectory"].erase("max_speed");
  report["trajectory"].erase("max_acc");
  report["trajectory"].erase("min_clearance_m");
  if (!scored) {
    report.erase("coverage");
    report.erase("explored_volume_m3");
    report.erase("reachable_volume_m3");
  }
  const harness::BagFrames& src = *source.value();
  report["replay"] = {{"bag", o.bag},
                      {"odometry", src.odometry()},
                      {"clouds", src.clouds()},
                      {"paired", src.paired()},
                      {"refused", src.refused()}};
  Status written =
      scored ? explore::writeRunFiles(o.out, report, rec, scored->world, *scored->gt, *scored->tracker, policy)
             : explore::writeCommonRunFiles(o.out, report, rec, name, policy.name());
  if (!written) fail("replay", written.error().describe());
  std::printf("%s: %zu frames of %zu clouds (%zu refused), %s, %zu waypoints, median %.3f ms/iteration -> %s\n",
              o.bag.c_str(), rec.iterations, src.clouds(), src.refused(), rec.finished ? "finished" : "not finished",
              policy.graph().waypointCount(), report["timing_ms"]["total"]["median"].get<double>(), o.out.c_str());
}

}  // namespace

void registerReplayCommand(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  o->edge.odom_topic = "/odom";
  o->edge.cloud_topic = "/cloud";
  CLI::App* c =
      app.add_subcommand("replay", "run the planner on a recorded bag (odometry + clouds), deterministically");
  c->add_option("bag", o->bag, "the bag")->required();
  c->add_option("--out", o->out, "output directory: report.json, progress.csv, coverage.png, map.png")
      ->capture_default_str();
  c->add_option("--config", o->config, "a run config YAML (the explorer's sections)");
  c->add_option("--world", o->world, "score coverage against this world from the recorded poses (as explore names it)");
  c->add_option("--seed", o->seed, "the ATSP's seed (and the world's, for a built-in one)")->capture_default_str();
  c->add_option("--odom-topic", o->edge.odom_topic, "nav_msgs/Odometry topic")->capture_default_str();
  c->add_option("--cloud-topic", o->edge.cloud_topic, "sensor_msgs/PointCloud2 or PointCloud topic")
      ->capture_default_str();
  c->add_option("--cloud-frame", o->edge.cloud_frame, "the clouds' frame")->capture_default_str();
  c->callback([o] { runReplay(*o); });
}

Result<nlohmann::json> runExploreToBag(const bench::MethodRun& run, const std::string& bag_path,
                                       const explore::ProgressFn& progress) {
  if (run.method != "topo") return Error{"--bag records the topological method only", "method"};
  explore::RunConfig rc = run.config;
  rc.setSeed(run.seed);
  if (Status s = rc.validate(); !s) return s.error();
  auto scored = bench::buildScoredWorld(run.world, run.seed, rc);
  if (!scored.ok()) return scored.error();
  bench::ScoredWorld& w = *scored.value();
  planner::ExplorerConfig ex = rc.explorer;
  ex.graph.bounds = Box{w.world.bounds.min, w.world.bounds.max};
  auto explorer = planner::Explorer::create(ex, rc.vehicle, harness::steadySeconds);
  if (!explorer.ok()) return explorer.error();
  planner::Explorer& policy = explorer.value();
  auto bag = harness::BagWriter::create(bag_path, rc.sensor.periodS(), 50.0, sceneOf(policy));
  if (!bag.ok()) return bag.error();
  auto counts = [&] { return std::make_pair(policy.graph().waypointCount(), policy.graph().frontierCount()); };
  auto rec = explore::simulate(w.world, *w.gt, *w.tracker, policy, rc, counts, progress, bag.value().get());
  bag.value()->close();
  if (!rec.ok()) return rec.error();
  nlohmann::json report = explore::topoReport(w.world.name, run.seed, rec.value(), policy);
  report["bag"] = {{"path", bag_path}, {"messages", bag.value()->messages()}};
  if (Status s = explore::writeRunFiles(run.out_dir, report, rec.value(), w.world, *w.gt, *w.tracker, policy); !s)
    return s.error();
  return report;
}

}  // namespace omnitopo::cli
