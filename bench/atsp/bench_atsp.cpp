// bench_atsp: the ATSP solvers on the TSPLIB instances of data/tsplib and on seeded generated families, each
// split into a tuning set (what the heuristic's constants were chosen on) and a held-out set (never used to
// choose anything), reported separately. Per instance: n, the optimum (published, or proven by the exact
// solver), the exact solver's result, and the heuristic (1) with its default budget, deterministic per seed,
// and (2) with the time budget of the goals (0.1 ms for n <= 10, 20 ms for n <= 70, 60 ms above) and the
// optimum as its target, which gives the time it took to reach it. Gaps are listed per seed. Times are this
// thread's CPU time (the injected clock of the budgeted runs is the same clock), steadier than wall time on a
// loaded machine. Prints markdown tables; asserts nothing.
// Usage: bench_atsp [--exact-time-limit SECONDS (10)] [--seeds N (5)]
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "omnitopo/app/tsplib/tsplib.h"
#include "omnitopo/solvers/atsp/families.h"
#include "omnitopo/solvers/atsp/solve.h"

using namespace omnitopo;

namespace {

/// This thread's CPU time in seconds (monotonic; unaffected by other processes on the machine).
double cpuS() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/// The goals' time budget for n nodes, seconds.
double goalBudgetS(std::size_t n) { return n <= 10 ? 1e-4 : n <= 70 ? 0.020 : 0.060; }

struct TsplibCase {
  const char* name;
  atsp::Cost optimum;  // published with TSPLIB
  bool held_out;
};

// The tuning set is what the local search's constants were measured on (the shared eight, and p43); the
// held-out instances were only ever run to produce this table.
constexpr TsplibCase kTsplib[] = {
    {"br17", 39, false},       {"ftv33", 1286, false}, {"ftv38", 1530, false}, {"p43", 5620, false},
    {"ftv47", 1776, false},    {"ft53", 6905, false},  {"ftv55", 1608, false}, {"ftv64", 1839, false},
    {"kro124p", 36230, false}, {"ftv35", 1473, true},  {"ftv44", 1613, true},  {"ft70", 38673, true},
    {"ftv70", 1950, true},     {"ftv170", 2755, true},
};

struct GeneratedCase {
  atsp::Family family;
  std::size_t n;
};

// Sizes where the exact solver proves the optimum within seconds (the assignment bound is weak on plane and
// road distances, so those stay small). Tuning seeds 1-3, held-out seeds 101-103.
constexpr GeneratedCase kGenerated[] = {
    {atsp::Family::Uniform, 30},  {atsp::Family::Uniform, 60},       {atsp::Family::Uniform, 100},
    {atsp::Family::Uniform, 170}, {atsp::Family::NearSymmetric, 16}, {atsp::Family::NearSymmetric, 24},
    {atsp::Family::Road, 24},     {atsp::Family::Road, 30},
};
constexpr std::uint64_t kTuningSeeds[] = {1, 2, 3};
constexpr std::uint64_t kHeldOutSeeds[] = {101, 102, 103};

std::string gapList(const std::vector<double>& gaps) {
  std::string s;
  char buf[32];
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s%.2f", k ? " / " : "", gaps[k]);
    s += buf;
  }
  return s;
}

double gapPct(atsp::Cost cost, atsp::Cost opt) {
  return opt > 0 ? 100.0 * static_cast<double>(cost - opt) / static_cast<double>(opt) : cost == opt ? 0.0 : 1e9;
}

/// One row: the heuristic's default runs and budgeted runs (seeds 1..seeds) on m against `opt`.
void heuristicColumns(const atsp::CostMatrix& m, atsp::Cost opt, int seeds) {
  std::vector<double> gaps, ms, bgaps, bms;
  int hits = 0, bhits = 0;
  const double budget = goalBudgetS(m.size());
  for (int seed = 1; seed <= seeds; ++seed) {
    atsp::Options o;
    o.seed = static_cast<std::uint64_t>(seed);
    const double c0 = cpuS();
    const auto h = atsp::solveLocalSearch(m, atsp::Mode::closed(0), o);
    ms.push_back((cpuS() - c0) * 1e3);
    gaps.push_back(gapPct(h.value().cost, opt));
    hits += h.value().cost == opt ? 1 : 0;
    o.now_s = cpuS;
    o.time_limit_s = budget;
    o.target_cost = opt;
    const auto b = atsp::solveLocalSearch(m, atsp::Mode::closed(0), o);
    bms.push_back(b.value().time_s * 1e3);
    bgaps.push_back(gapPct(b.value().cost, opt));
    bhits += b.value().cost == opt ? 1 : 0;
  }
  std::printf(" %d/%d | %s | %.2f | %g | %d/%d | %s | %.2f | %.2f |", hits, seeds, gapList(gaps).c_str(), median(ms),
              budget * 1e3, bhits, seeds, gapList(bgaps).c_str(), median(bms),
              *std::max_element(bms.begin(), bms.end()));
}

std::string exactResult(const Result<atsp::Solution>& ex) {
  if (!ex) return ex.error().describe();
  if (ex.value().proven_optimal) return "proven " + std::to_string(ex.value().cost);
  char buf[128];
  std::snprintf(buf, sizeof buf, "%lld, bound %lld, gap %.2f%%", static_cast<long long>(ex.value().cost),
                static_cast<long long>(ex.value().lower_bound), atsp::gapPercent(ex.value()));
  return buf;
}

void tableHeader(const char* first) {
  std::printf(
      "| %s | n | optimum | exact result | exact ms | default hits | default gap %% per seed | default median ms | "
      "budget ms | budgeted hits | budgeted gap %% per seed | median ms to optimum or budget | max ms |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      first);
}

}  // namespace

int main(int argc, char** argv) {
  double exact_limit_s = 10.0;
  int seeds = 5;
  CLI::App app{"bench_atsp: the ATSP solvers on data/tsplib and on generated families, tuning and held-out"};
  app.add_option("--exact-time-limit", exact_limit_s, "exact solver's time limit per instance, seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--seeds", seeds, "heuristic seeds 1..N per instance")->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);
  atsp::Options eo;
  eo.now_s = cpuS;
  eo.time_limit_s = exact_limit_s;
  eo.node_limit = std::numeric_limits<std::uint64_t>::max();
  eo.memory_limit_bytes = std::size_t{1} << 30;
  std::printf(
      "heuristic: seeds 1-%d; default = no clock, kick budget (deterministic per seed); budgeted = the goal's\n"
      "time budget with the optimum as target. Exact: time limit %.0f s. Times: thread CPU ms.\n\n",
      seeds, exact_limit_s);
  for (const bool held_out : {false, true}) {
    std::printf("TSPLIB, %s set\n\n", held_out ? "HELD-OUT" : "tuning");
    tableHeader("instance");
    for (const TsplibCase& k : kTsplib) {
      if (k.held_out != held_out) continue;
      const auto inst = tsplib::load(std::string(OMNITOPO_DATA_DIR) + "/tsplib/" + k.name + ".atsp");
      if (!inst) {
        std::printf("| %s | load error: %s |\n", k.name, inst.error().describe().c_str());
        continue;
      }
      const auto& m = inst.value().matrix;
      const double c0 = cpuS();
      const auto ex = atsp::solveExact(m, atsp::Mode::closed(0), eo);
      const double ex_ms = (cpuS() - c0) * 1e3;
      std::printf("| %s | %zu | %lld | %s | %.1f |", k.name, m.size(), static_cast<long long>(k.optimum),
                  exactResult(ex).c_str(), ex_ms);
      heuristicColumns(m, k.optimum, seeds);
      std::printf("\n");
    }
    std::printf("\n");
  }
  for (const bool held_out : {false, true}) {
    std::printf("generated families, %s seeds (%s); optimum proven by the exact solver\n\n",
                held_out ? "HELD-OUT" : "tuning", held_out ? "101-103" : "1-3");
    tableHeader("family, seed");
    const std::vector<std::uint64_t> set_seeds =
        held_out ? std::vector<std::uint64_t>(std::begin(kHeldOutSeeds), std::end(kHeldOutSeeds))
                 : std::vector<std::uint64_t>(std::begin(kTuningSeeds), std::end(kTuningSeeds));
    for (const GeneratedCase& g : kGenerated)
      for (const std::uint64_t seed : set_seeds) {
        const atsp::CostMatrix m = atsp::generateInstance(g.family, g.n, seed);
        const double c0 = cpuS();
        const auto ex = atsp::solveExact(m, atsp::Mode::closed(0), eo);
        const double ex_ms = (cpuS() - c0) * 1e3;
        std::printf("| %s, %llu | %zu | %s | %s | %.1f |", std::string(atsp::familyName(g.family)).c_str(),
                    static_cast<unsigned long long>(seed), g.n,
                    ex && ex.value().proven_optimal ? std::to_string(ex.value().cost).c_str() : "-",
                    exactResult(ex).c_str(), ex_ms);
        if (ex && ex.value().proven_optimal) heuristicColumns(m, ex.value().cost, seeds);
        std::printf("\n");
      }
    std::printf("\n");
  }

  std::printf(
      "small uniform instances (the frontier case; goal 0.1 ms for n <= 10): default heuristic against\n"
      "Held-Karp, 20 instances each, held-out seeds 201-220; times are medians in CPU ms\n\n"
      "| n | heuristic hits | heuristic proven | heuristic median ms | heuristic max ms | Held-Karp median ms |\n"
      "|---|---|---|---|---|---|\n");
  for (std::size_t n : {5, 8, 10, 12}) {
    std::vector<double> th, te;
    int hits = 0, proven = 0;
    for (std::uint64_t seed = 201; seed <= 220; ++seed) {
      const auto m = atsp::generateInstance(atsp::Family::Uniform, n, seed);
      atsp::Options o;
      o.seed = seed;
      double c0 = cpuS();
      const auto h = atsp::solveLocalSearch(m, atsp::Mode::closed(0), o);
      th.push_back((cpuS() - c0) * 1e3);
      c0 = cpuS();
      const auto e = atsp::solveHeldKarp(m, atsp::Mode::closed(0), o);
      te.push_back((cpuS() - c0) * 1e3);
      hits += h.value().cost == e.value().cost ? 1 : 0;
      proven += h.value().proven_optimal ? 1 : 0;
    }
    std::printf("| %zu | %d/20 | %d/20 | %.4f | %.4f | %.4f |\n", n, hits, proven, median(th),
                *std::max_element(th.begin(), th.end()), median(te));
  }

  std::printf(
      "\nsolve() (the planner's call) on open paths from node 0 with its 50 ms budget, uniform instances,\n"
      "seeds 301-305; times are medians in CPU ms\n\n"
      "| n | solve() median ms | solver | proven |\n|---|---|---|---|\n");
  for (std::size_t n : {8, 12, 20, 50, 100}) {
    std::vector<double> so;
    int proven = 0;
    std::string solver;
    for (std::uint64_t seed = 301; seed <= 305; ++seed) {
      const auto m = atsp::generateInstance(atsp::Family::Uniform, n, seed);
      atsp::Options o;
      o.seed = seed;
      o.now_s = cpuS;
      o.time_limit_s = 0.05;
      const double c0 = cpuS();
      const auto c = atsp::solve(m, atsp::Mode::openFrom(0), o);
      so.push_back((cpuS() - c0) * 1e3);
      solver = c.value().solver;
      proven += c.value().proven_optimal ? 1 : 0;
    }
    std::printf("| %zu | %.3f | %s | %d/5 |\n", n, median(so), solver.c_str(), proven);
  }
  return 0;
}
