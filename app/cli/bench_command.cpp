#include "omnitopo/app/cli/bench_command.h"

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "omnitopo/app/bench/bench.h"
#include "omnitopo/app/cli/data_dir.h"

namespace omnitopo::cli {

void registerBenchCommand(CLI::App& app) {
  auto opts = std::make_shared<bench::BenchOptions>();
  opts->data_dir = dataDir();
  CLI::App* b = app.add_subcommand("bench", "both methods (topo, dense) on the benchmark worlds: tables and plots");
  b->add_flag("--quick", opts->quick, "a small corridor and a 30 m tunnel with short runs (under 3 minutes)");
  b->add_option("--out", opts->out_dir, "output directory: bench.md, bench.json, plots, runs/")->capture_default_str();
  b->add_option("--data", opts->data_dir, "the data folder whose worlds/ are run")->capture_default_str();
  b->add_option("--jobs", opts->jobs, "runs at a time (1 keeps the timings free of contention)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  b->add_option("--max-sim-time", opts->max_sim_time_s, "cap every run at this many simulated seconds")
      ->check(CLI::PositiveNumber);
  b->callback([opts] {
    if (Status s = bench::runBench(*opts); !s) {
      std::fprintf(stderr, "omnitopo bench: %s\n", s.error().describe().c_str());
      std::exit(1);
    }
  });
}

}  // namespace omnitopo::cli
