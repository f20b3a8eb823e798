#pragma once
// One simulated exploration run of either method ("topo" or "dense") in one world, leaving the same files as
// `omnitopo explore` (report.json, progress.csv, coverage.png, map.png). Used by `explore` and by `bench`.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "omnitopo/app/explore/run_config.h"
#include "omnitopo/app/explore/simulation.h"
#include "omnitopo/planner/explorer.h"
#include "omnitopo/sim/world.h"

namespace omnitopo::bench {

/// A world as a run names it: a built-in name or a world YAML path, or the built-in tunnel at a length.
struct WorldSpec {
  std::string name_or_path = "tunnel";
  double tunnel_length_m = 0.0;  ///< > 0: sim::tunnelOfLength(this), named "tunnel_<L>m"
};

/// The world of a spec (seeded for built-in ones); vehicle_radius for the start check of YAML worlds.
Result<sim::World> buildWorld(const WorldSpec& spec, std::uint64_t seed, double vehicle_radius);

/// What every run needs before a policy: the world, its ground truth and the coverage tracker over the space
/// reachable from the start (the tracker points to the ground truth, so the whole stays where it was built).
struct ScoredWorld {
  sim::World world;
  std::optional<sim::GroundTruth> gt;
  std::optional<sim::CoverageTracker> tracker;
};

/// The scored world of a spec: buildWorld, its ground truth, the start clear of the vehicle, the reachable set.
Result<std::unique_ptr<ScoredWorld>> buildScoredWorld(const WorldSpec& spec, std::uint64_t seed,
                                                      const explore::RunConfig& rc);

/// A flight of the topological explorer: the explorer as it ended (its graph and statistics) and the record.
struct TopoFlight {
  std::unique_ptr<planner::Explorer> explorer;
  explore::RunRecord record;
};

/// Flies the topological explorer of rc (rc.explorer within the world's bounds, rc.vehicle's limits, timed on
/// the steady clock) over s until it finishes, collides or the time runs out: what `omnitopo explore` flies by
/// default. rc is used as given (seeded and validated by the caller). checkpoints: its save and resume parts (the
/// policy hooks are the explorer's, filled in here); nullptr or neither part set: no checkpoint.
Result<TopoFlight> flyTopo(ScoredWorld& s, const explore::RunConfig& rc, const explore::ProgressFn& progress = {},
                           const explore::Checkpointing* checkpoints = nullptr);

/// Everything one run needs.
struct MethodRun {
  WorldSpec world;
  std::string method = "topo";  ///< "topo" or "dense"
  std::uint64_t seed = 1;
  explore::RunConfig config = explore::defaultRunConfig();  ///< seeds are set from `seed`
  std::string out_dir;
  /// Simulated seconds between checkpoints (topo only, CKPT-3); 0: none.
  double checkpoint_every_s = 0.0;
  /// Where checkpoints are written; empty: out_dir/checkpoint.bin.
  std::string checkpoint_path;
  /// A checkpoint file to resume from (of the same world and config, CKPT-4); empty: a fresh run.
  std::string resume_path;
};

/// Runs it and writes its files into out_dir; returns the report.json object. Errors name the bad input.
Result<nlohmann::json> runMethod(const MethodRun& run, const explore::ProgressFn& progress = {});

/// Builds only the run's world, ground truth and coverage sets, no policy: what the simulator alone holds
/// (for attributing peak RSS). Returns the ground truth's cell count.
Result<std::size_t> buildSimulatorOnly(const MethodRun& run);

}  // namespace omnitopo::bench
