// Soak (issue 18): the default `omnitopo explore` planner run again and again in one process on the same world
// and seed until at least --iterations planning iterations have run. Every run is the same run (determinism),
// so any drift between the first and the last is the process's: memory kept (peak and current RSS after each
// run) and time per iteration (median of each run). Prints both at the start and the end and their ratio;
// asserts nothing (figures, not timed tests).
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "omnitopo/app/bench/method_run.h"
#include "omnitopo/app/explore/run_report.h"
#include "omnitopo/app/explore/simulation.h"
#include "omnitopo/harness/clock.h"
#include "omnitopo/planner/explorer.h"

namespace {
// A field of /proc/self/status in kB (VmRSS: resident now, VmHWM: peak resident).
long procStatusKb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = std::string(field) + ":";
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size()));
  return -1;
}

struct RunFigures {
  std::size_t iterations = 0;
  double median_ms = 0.0, coverage = 0.0;
  long rss_kb = 0, peak_kb = 0;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace omnitopo;
  CLI::App app{"soak: the default planner run repeatedly in one process; memory and time per iteration, first vs last"};
  std::string world = "tunnel";
  std::uint64_t seed = 1;
  std::size_t target_iterations = 100000;
  app.add_option("--world", world, "built-in world, gen:... or a world YAML")->capture_default_str();
  app.add_option("--seed", seed, "seed of every run")->capture_default_str();
  app.add_option("--iterations", target_iterations, "run until at least this many planning iterations")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  std::vector<RunFigures> runs;
  std::size_t total = 0;
  const double t0 = harness::steadySeconds();
  while (total < target_iterations) {
    explore::RunConfig rc = explore::defaultRunConfig();
    rc.setSeed(seed);
    auto scored = bench::buildScoredWorld(bench::WorldSpec{world}, seed, rc);
    if (!scored.ok()) {
      std::fprintf(stderr, "soak: %s\n", scored.error().describe().c_str());
      return 1;
    }
    auto flight = bench::flyTopo(*scored.value(), rc);
    if (!flight.ok()) {
      std::fprintf(stderr, "soak: %s\n", flight.error().describe().c_str());
      return 1;
    }
    const explore::RunRecord& rec = flight.value().record;
    std::vector<double> ms;
    ms.reserve(rec.timings.size());
    for (const planner::IterationTiming& t : rec.timings) ms.push_back(t.total_ms);
    RunFigures f{rec.iterations, explore::summarise(ms).median, rec.coverage, procStatusKb("VmRSS"),
                 procStatusKb("VmHWM")};
    runs.push_back(f);
    total += f.iterations;
    std::printf(
        "soak: run %zu: %zu iterations (total %zu), median %.4f ms, coverage %.2f %%, RSS %ld kB, peak %ld kB\n",
        runs.size(), f.iterations, total, f.median_ms, 100.0 * f.coverage, f.rss_kb, f.peak_kb);
    std::fflush(stdout);
  }
  const RunFigures& a = runs.front();
  const RunFigures& b = runs.back();
  std::printf("soak: %s seed %llu, %zu runs, %zu planning iterations in %.0f s wall\n", world.c_str(),
              static_cast<unsigned long long>(seed), runs.size(), total, harness::steadySeconds() - t0);
  std::printf("soak: RSS after the first run %ld kB, after the last %ld kB (last / first %.3f); peak %ld -> %ld kB\n",
              a.rss_kb, b.rss_kb, static_cast<double>(b.rss_kb) / static_cast<double>(a.rss_kb), a.peak_kb, b.peak_kb);
  std::printf("soak: median iteration first run %.4f ms, last run %.4f ms (last / first %.3f)\n", a.median_ms,
              b.median_ms, b.median_ms / a.median_ms);
  return 0;
}
