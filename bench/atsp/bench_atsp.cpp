// bench_atsp: for every file in data/tsplib, n, optimum, exact (time, proven or gap) and heuristic
// (optimum hits, worst gap, median wall and CPU time over seeds 1-5; hits and worst gap over seeds 1-20); then random
// instances (heuristic and solve() median times). Prints markdown tables; asserts nothing. Usage: bench_atsp
// [--exact-time-limit SECONDS (default 10)]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "omnitopo/app/tsplib/tsplib.h"
#include "omnitopo/solvers/atsp/solve.h"

using namespace omnitopo;

namespace {

double nowS() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Wall time of one call in ms (the solver's own time_s includes the same work).
template <class F>
double timeMs(F&& f) {
  const double t0 = nowS();
  f();
  return (nowS() - t0) * 1e3;
}

/// Process CPU time in ms: on the shared build machine (load 7-8 on 2 cores) wall time is 2x or more of it
/// and varies run to run; CPU time is the steadier figure to compare versions by.
double cpuMs() { return 1e3 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

atsp::CostMatrix randomMatrix(std::size_t n, std::uint64_t seed) {
  std::vector<atsp::Cost> v(n * n);
  std::uint64_t s = seed * 0x9E3779B97F4A7C15ULL + 1;
  for (auto& c : v) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    c = static_cast<atsp::Cost>((s >> 33) % 1000);
  }
  return atsp::CostMatrix::fromRowMajor(n, std::move(v)).value();
}

}  // namespace

int main(int argc, char** argv) {
  double exact_limit_s = 10.0;
  CLI::App app{"bench_atsp: the ATSP solvers on data/tsplib and on random instances"};
  app.add_option("--exact-time-limit", exact_limit_s, "exact solver's time limit per instance, seconds")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  const std::map<std::string, atsp::Cost> optimum{{"br17", 39},   {"ftv33", 1286}, {"ftv38", 1530}, {"ftv47", 1776},
                                                  {"ft53", 6905}, {"ftv55", 1608}, {"ftv64", 1839}, {"kro124p", 36230}};
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(OMNITOPO_DATA_DIR) + "/tsplib"))
    if (e.path().extension() == ".atsp") files.push_back(e.path());
  std::sort(files.begin(), files.end(), [&](const auto& a, const auto& b) {  // by size, as TSPLIB lists them
    const auto sa = std::filesystem::file_size(a), sb = std::filesystem::file_size(b);
    return sa != sb ? sa < sb : a < b;
  });
  std::printf(
      "exact: time limit %.0f s per instance (steady_clock); heuristic: default options, seeds 1-5 (times, hits, "
      "gaps) and 1-20 (the last two columns)\n\n",
      exact_limit_s);
  std::printf(
      "| instance | n | optimum | exact solver | exact time (ms) | exact result | heuristic hits | "
      "heuristic worst gap %% | heuristic median gap %% | heuristic median time (ms) | heuristic median CPU (ms) | "
      "hits seeds 1-20 | worst gap %% seeds 1-20 |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& path : files) {
    const auto inst = tsplib::load(path.string());
    if (!inst) {
      std::printf("| %s | load error: %s |\n", path.filename().c_str(), inst.error().describe().c_str());
      continue;
    }
    const auto& m = inst.value().matrix;
    const auto it = optimum.find(inst.value().name);
    const atsp::Cost opt = it == optimum.end() ? -1 : it->second;
    atsp::Options eo;
    eo.now_s = nowS;
    eo.time_limit_s = exact_limit_s;
    eo.node_limit = std::numeric_limits<std::uint64_t>::max();
    Result<atsp::Solution> ex = Error{"not run", ""};
    const double ex_ms = timeMs([&] { ex = atsp::solveExact(m, atsp::Mode::closed(0), eo); });
    std::string ex_result;
    if (!ex) {
      ex_result = ex.error().describe();
    } else if (ex.value().proven_optimal) {
      ex_result = "proven " + std::to_string(ex.value().cost);
    } else {
      char buf[128];
      std::snprintf(buf, sizeof buf, "%lld, bound %lld, gap %.2f%% (%s)", static_cast<long long>(ex.value().cost),
                    static_cast<long long>(ex.value().lower_bound), atsp::gapPercent(ex.value()),
                    ex.value().stop == atsp::StopReason::TimeLimit ? "time limit" : "node limit");
      ex_result = buf;
    }
    std::vector<double> times, cpu, gaps;
    int hits = 0, hits20 = 0;
    double worst20 = 0.0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      atsp::Options ho;
      ho.seed = seed;
      Result<atsp::Solution> h = Error{"not run", ""};
      const double c0 = cpuMs();
      const double ms = timeMs([&] { h = atsp::solveLocalSearch(m, atsp::Mode::closed(0), ho); });
      const double cpu_ms = cpuMs() - c0;
      const double gap = 100.0 * static_cast<double>(h.value().cost - opt) / static_cast<double>(opt);
      hits20 += h.value().cost == opt ? 1 : 0;
      worst20 = std::max(worst20, gap);
      if (seed > 5) continue;  // times, hits and gaps of the first columns stay over seeds 1-5
      times.push_back(ms);
      cpu.push_back(cpu_ms);
      gaps.push_back(gap);
      hits += h.value().cost == opt ? 1 : 0;
    }
    std::printf("| %s | %zu | %lld | %s | %.1f | %s | %d/5 | %.2f | %.2f | %.2f | %.2f | %d/20 | %.2f |\n",
                inst.value().name.c_str(), m.size(), static_cast<long long>(opt), ex ? ex.value().solver.c_str() : "-",
                ex_ms, ex_result.c_str(), hits, *std::max_element(gaps.begin(), gaps.end()), median(gaps),
                median(times), median(cpu), hits20, worst20);
  }

  std::printf(
      "\nrandom asymmetric instances, costs uniform in [0, 1000), 5 instances/seeds each, closed tour and\n"
      "open path from node 0 (the planner's case); times are medians in ms\n\n");
  std::printf(
      "| n | heuristic closed | heuristic open | solve() open | solve() solver | solve() proven | "
      "heuristic gap to solve() %% (worst) |\n|---|---|---|---|---|---|---|\n");
  for (std::size_t n : {8, 10, 12, 20, 50, 100}) {
    std::vector<double> hc, ho, so;
    int proven = 0;
    double worst_gap = 0.0;
    std::string solver;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const auto m = randomMatrix(n, seed);
      atsp::Options o;
      o.seed = seed;
      Result<atsp::Solution> a = Error{"", ""}, b = Error{"", ""}, c = Error{"", ""};
      hc.push_back(timeMs([&] { a = atsp::solveLocalSearch(m, atsp::Mode::closed(0), o); }));
      ho.push_back(timeMs([&] { b = atsp::solveLocalSearch(m, atsp::Mode::openFrom(0), o); }));
      atsp::Options so_opt = o;
      so_opt.now_s = nowS;
      so_opt.time_limit_s = 0.05;  // the planner's budget
      so.push_back(timeMs([&] { c = atsp::solve(m, atsp::Mode::openFrom(0), so_opt); }));
      solver = c.value().solver;
      proven += c.value().proven_optimal ? 1 : 0;
      if (c.value().cost > 0)
        worst_gap = std::max(worst_gap, 100.0 * static_cast<double>(b.value().cost - c.value().cost) /
                                            static_cast<double>(c.value().cost));
    }
    std::printf("| %zu | %.3f | %.3f | %.3f | %s | %d/5 | %.2f |\n", n, median(hc), median(ho), median(so),
                solver.c_str(), proven, worst_gap);
  }

  std::printf(
      "\nsmall random instances (the frontier case), closed tour: heuristic against Held-Karp's optimum,\n"
      "20 instances each (instance seed = heuristic seed); times are medians in ms\n\n");
  std::printf(
      "| n | heuristic hits | heuristic worst gap %% | heuristic mean gap %% | heuristic median time | "
      "Held-Karp median time |\n|---|---|---|---|---|---|\n");
  for (std::size_t n : {8, 10, 12}) {
    std::vector<double> th, te;
    int hits = 0;
    double worst = 0.0, sum = 0.0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const auto m = randomMatrix(n, seed + 100);
      atsp::Options o;
      o.seed = seed;
      Result<atsp::Solution> h = Error{"", ""}, e = Error{"", ""};
      th.push_back(timeMs([&] { h = atsp::solveLocalSearch(m, atsp::Mode::closed(0), o); }));
      te.push_back(timeMs([&] { e = atsp::solveHeldKarp(m, atsp::Mode::closed(0), o); }));
      const double gap = e.value().cost > 0 ? 100.0 * static_cast<double>(h.value().cost - e.value().cost) /
                                                  static_cast<double>(e.value().cost)
                                            : 0.0;
      hits += h.value().cost == e.value().cost ? 1 : 0;
      worst = std::max(worst, gap);
      sum += gap;
    }
    std::printf("| %zu | %d/20 | %.2f | %.2f | %.3f | %.3f |\n", n, hits, worst, sum / 20.0, median(th), median(te));
  }
  return 0;
}
