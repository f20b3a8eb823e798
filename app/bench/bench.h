#pragma once
// `omnitopo bench`: both methods on the same worlds, seeds and frames, each run in a forked child process (its
// peak RSS is the child's own, and a crash stays in the child); the paper's Table I (map memory) and Table II
// (ms per iteration) side by side, coverage and explored volume over time, per-run outcomes and a tunnel-length
// scaling table, as DIR/bench.md, DIR/bench.json and PNG plots.

#include <cstdint>
#include <string>
#include <vector>

#include "omnitopo/app/bench/method_run.h"
#include "omnitopo/core/result.h"

namespace omnitopo::bench {

/// One world of the benchmark.
struct Scenario {
  std::string name;  ///< as tables print it
  WorldSpec world;
  std::vector<std::uint64_t> seeds;  ///< each run once per method
  double max_sim_time_s = 1800.0;
  double tunnel_length_m = 0.0;  ///< > 0: a row of the scaling table (seed 1)
};

/// The scenarios: quick (a small corridor and a 30 m tunnel, short runs) or full (tunnel and forest at the
/// paper's sizes with 3 seeds, every world of data_dir/worlds with 1, tunnels of 30, 60, 240 m with 1).
std::vector<Scenario> benchScenarios(bool quick, const std::string& data_dir);

/// The default run config with the segment follower as local motion.
explore::RunConfig followerRunConfig();

/// How a bench is run.
struct BenchOptions {
  bool quick = false;
  std::string out_dir = "out/bench";
  std::string data_dir;         ///< the data folder (its worlds/ are run)
  int jobs = 1;                 ///< children at a time; 1 keeps timings free of contention
  double max_sim_time_s = 0.0;  ///< > 0: caps every scenario's sim time (a shorter full run)
  /// Both methods fly the reference segment follower: the dense baseline has no other local motion, and the
  /// tables compare mapping and global planning on the same frames, not local motion.
  explore::RunConfig config = followerRunConfig();
};

/// Runs everything and writes the outputs; progress on stderr. Error when nothing could be written.
Status runBench(const BenchOptions& options);

}  // namespace omnitopo::bench
