#include "omnitopo/app/bench/method_run.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "omnitopo/app/bench/dense_report.h"
#include "omnitopo/app/explore/checkpoint_file.h"
#include "omnitopo/app/explore/run_report.h"
#include "omnitopo/harness/clock.h"
#include "omnitopo/sim/builtin_worlds.h"
#include "omnitopo/sim/world_source.h"

namespace omnitopo::bench {

namespace {
Result<std::unique_ptr<ScoredWorld>> simulator(const MethodRun& run, explore::RunConfig& rc) {
  rc.setSeed(run.seed);
  if (Status s = rc.validate(); !s) return s.error();
  return buildScoredWorld(run.world, run.seed, rc);
}

dense::SensorLayout layoutOf(const sim::SensorConfig& s) {
  dense::SensorLayout l;
  l.azimuth_step_deg = s.azimuth_step_deg;
  l.elevation_min_deg = s.elevation_min_deg;
  l.elevation_max_deg = s.elevation_max_deg;
  l.elevation_step_deg = s.elevation_step_deg;
  l.d_max = s.d_max;
  l.range_noise_k = s.noise ? s.range_noise_k : 0.0;
  return l;
}
}  // namespace

Result<sim::World> buildWorld(const WorldSpec& spec, std::uint64_t seed, double vehicle_radius) {
  if (spec.tunnel_length_m > 0.0) {
    if (!(spec.tunnel_length_m >= 10.0 && spec.tunnel_length_m <= 2000.0))
      return Error{"must be in [10, 2000] metres", "tunnel_length_m"};
    const sim::TunnelConfig cfg = sim::tunnelOfLength(spec.tunnel_length_m);
    if (Status s = cfg.validate(); !s) return s.error();
    sim::World w = sim::makeTunnel(cfg, seed);
    w.name = "tunnel_" + std::to_string(static_cast<int>(std::lround(spec.tunnel_length_m))) + "m";
    return w;
  }
  sim::WorldLoadConfig load;
  load.vehicle_radius = vehicle_radius;
  return sim::makeWorld(spec.name_or_path, seed, load);
}

Result<std::unique_ptr<ScoredWorld>> buildScoredWorld(const WorldSpec& spec, std::uint64_t seed,
                                                      const explore::RunConfig& rc) {
  auto world = buildWorld(spec, seed, rc.vehicle.radius);
  if (!world.ok()) return world.error();
  auto gt = sim::GroundTruth::build(world.value(), rc.ground_truth);
  if (!gt.ok()) return gt.error();
  if (Status s = sim::checkStartClear(world.value(), rc.vehicle.radius); !s) return s.error();
  auto reachable = sim::computeReachable(gt.value(), world.value().start, rc.vehicle.radius);
  if (!reachable.ok()) return reachable.error();
  auto out = std::make_unique<ScoredWorld>();
  out->world = std::move(world).value();
  out->gt.emplace(std::move(gt).value());
  out->tracker.emplace(*out->gt, std::move(reachable).value());
  return out;
}

Result<std::size_t> buildSimulatorOnly(const MethodRun& run) {
  explore::RunConfig rc = run.config;
  auto s = simulator(run, rc);
  if (!s.ok()) return s.error();
  return s.value()->gt->cellCount();
}

Result<TopoFlight> flyTopo(ScoredWorld& s, const explore::RunConfig& rc, const explore::ProgressFn& progress,
                           const explore::Checkpointing* checkpoints) {
  planner::ExplorerConfig ex = rc.explorer;
  ex.graph.bounds = Box{s.world.bounds.min, s.world.bounds.max};
  auto created = planner::Explorer::create(ex, rc.vehicle, harness::steadySeconds);
  if (!created.ok()) return created.error();
  auto explorer = std::make_unique<planner::Explorer>(std::move(created).value());
  const planner::Explorer& policy = *explorer;
  auto counts = [&] { return std::make_pair(policy.graph().waypointCount(), policy.graph().frontierCount()); };
  explore::Checkpointing hooks;
  const bool checkpointed = checkpoints && (checkpoints->save || !checkpoints->resume.empty());
  if (checkpointed) {
    hooks = *checkpoints;
    planner::Explorer& e = *explorer;
    hooks.save_policy = [&e](StateWriter& out) { e.saveState(out); };
    hooks.load_policy = [&e](StateReader& in) { return e.loadState(in); };
  }
  auto rec = explore::simulate(s.world, *s.gt, *s.tracker, *explorer, rc, counts, progress, nullptr,
                               checkpointed ? &hooks : nullptr);
  if (!rec.ok()) return rec.error();
  return TopoFlight{std::move(explorer), std::move(rec).value()};
}

Result<nlohmann::json> runMethod(const MethodRun& run, const explore::ProgressFn& progress) {
  if (run.method != "topo" && run.method != "dense")
    return Error{"unknown method '" + run.method + "' (known: dense, topo)", "method"};
  explore::RunConfig rc = run.config;
  auto simulated = simulator(run, rc);
  if (!simulated.ok()) return simulated.error();
  sim::World& world = simulated.value()->world;
  const sim::GroundTruth& gt = *simulated.value()->gt;
  sim::CoverageTracker& tracker = *simulated.value()->tracker;
  const Box bounds{world.bounds.min, world.bounds.max};
  nlohmann::json report;
  const bool checkpointed = run.checkpoint_every_s > 0.0 || !run.resume_path.empty();
  if (checkpointed && run.method != "topo")
    return Error{"checkpoints are made of the topological explorer only (--method topo)", "method"};
  if (run.method == "topo") {
    explore::Checkpointing ckpt;
    std::vector<double> write_ms;  // each checkpoint's write (encode, write, fsync, rename), milliseconds
    std::size_t last_bytes = 0;
    const std::string path = run.checkpoint_path.empty() ? run.out_dir + "/checkpoint.bin" : run.checkpoint_path;
    if (!run.resume_path.empty()) {
      auto payload = explore::readCheckpointFile(run.resume_path);
      if (!payload.ok()) return payload.error();
      ckpt.resume = std::move(payload).value();
      ckpt.resume_offset = explore::kCheckpointHeaderBytes;
    }
    if (run.checkpoint_every_s > 0.0) {
      std::error_code ec;
      if (const auto dir = std::filesystem::path(path).parent_path(); !dir.empty())
        std::filesystem::create_directories(dir, ec);
      if (ec) return Error{"cannot create the checkpoint's folder: " + ec.message(), path};
      ckpt.every_s = run.checkpoint_every_s;
      // A failed write keeps the last good checkpoint and the flight going: it is said once, on stderr.
      ckpt.save = [&, warned = false](const std::vector<std::uint8_t>& payload, double) mutable {
        const double t0 = harness::steadySeconds();
        const Status s = explore::writeCheckpointFile(path, payload);
        if (s) {
          write_ms.push_back((harness::steadySeconds() - t0) * 1e3);
          last_bytes = payload.size() + explore::kCheckpointHeaderBytes + 4;
        } else if (!warned) {
          std::fprintf(stderr, "omnitopo explore: checkpoint not written: %s\n", s.error().describe().c_str());
          warned = true;
        }
        return true;
      };
    }
    auto flight = flyTopo(*simulated.value(), rc, progress, &ckpt);
    if (!flight.ok()) return flight.error();
    if (const auto at = flight.value().record.resumed_at_s)
      std::printf("resumed from %s at sim time %.1f s\n", run.resume_path.c_str(), *at);
    if (!write_ms.empty()) {
      const explore::TimingSummary w = explore::summarise(write_ms);
      std::printf("checkpoints: %zu written to %s, the last %zu bytes, write median %.2f ms (max %.2f ms)\n",
                  write_ms.size(), path.c_str(), last_bytes, w.median, w.max);
    }
    const planner::Explorer& policy = *flight.value().explorer;
    const explore::RunRecord& rec = flight.value().record;
    report = explore::topoReport(world.name, run.seed, rec, policy);
    if (Status s = explore::writeRunFiles(run.out_dir, report, rec, world, gt, tracker, policy); !s) return s.error();
  } else {
    auto explorer =
        dense::DenseExplorer::create(rc.dense, bounds, layoutOf(rc.sensor), rc.vehicle, harness::steadySeconds);
    if (!explorer.ok()) return explorer.error();
    dense::DenseExplorer& policy = explorer.value();
    auto counts = [&] { return std::make_pair(policy.targets().size(), policy.stats().last_clusters); };
    auto rec = explore::simulate(world, gt, tracker, policy, rc, counts, progress);
    if (!rec.ok()) return rec.error();
    report = denseReport(world.name, run.seed, rec.value(), policy);
    if (Status s = writeDenseRunFiles(run.out_dir, report, rec.value(), world, gt, tracker, policy); !s)
      return s.error();
  }
  return report;
}

}  // namespace omnitopo::bench
