// bench_core: the core's hot paths on realistic inputs. Prints figures; asserts nothing.
//   BM_Descriptor/N            makeDescriptor on an omnidirectional cloud of N points (walls at 0.5-8 m, all
//                              heights, 2 % NaN), default config, slightly tilted body
//   BM_FrontierCandidates/cfg  frontierCandidates on descriptors of such clouds (0 = default, 1 = paper-literal)
//   BM_Visit/N                 one TopoGraph::visit of a fresh frontier at the centre of a graph of about N nodes:
//                              a 2 m grid of waypoints in a pillar forest, area growing with N (constant density)
// Build it with ci/build.sh release: checked builds run O(N) invariant checks after every mutation.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "omnitopo/core/descriptor.h"
#include "omnitopo/core/frontier.h"
#include "omnitopo/core/topo_graph.h"
#include "omnitopo/core/visibility.h"

namespace {

using namespace omnitopo;

// A deterministic generator, the same on every machine.
struct Rng {
  std::uint64_t s;
  explicit Rng(std::uint64_t seed) : s(seed * 0x9E3779B97F4A7C15ull + 1) {}
  double uniform() {  // [0, 1)
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) / static_cast<double>(1ull << 53);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
};

// ---- point clouds -----------------------------------------------------------------------------------------

// An omnidirectional frame in a 12 m x 8 m room seen off-centre, with clutter (boxes, people) at 0.5-3 m in a
// third of the directions; points at every height from floor to ceiling; 2 % NaN (stereo dropouts).
struct Cloud {
  std::vector<Point3f> points_B;
  Eigen::Matrix3d R_W_B;
};

Cloud makeCloud(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  Cloud c;
  c.R_W_B = (Eigen::AngleAxisd(0.6 + 0.1 * static_cast<double>(seed), Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.04, Eigen::Vector3d::UnitY()))
                .toRotationMatrix();
  const Eigen::Matrix3d R_B_W = c.R_W_B.transpose();
  // Clutter: 24 azimuth bins of 15 degrees, a third of them with an object at 0.5-3 m.
  double clutter[24];
  for (double& d : clutter) d = rng.uniform() < 1.0 / 3.0 ? rng.uniform(0.5, 3.0) : 0.0;
  const double x_pos = 7.0, x_neg = 5.0, y_pos = 3.0, y_neg = 5.0;  // wall distances: up to ~8 m in the corners
  c.points_B.reserve(n);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    if (rng.uniform() < 0.02) {
      c.points_B.emplace_back(nan, nan, nan);
      continue;
    }
    const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double ca = std::cos(a), sa = std::sin(a);
    double r = std::min(ca > 0 ? x_pos / ca : x_neg / -ca, sa > 0 ? y_pos / sa : y_neg / -sa);
    const double cl = clutter[static_cast<int>(a / (2.0 * std::numbers::pi) * 24.0) % 24];
    if (cl > 0.0 && rng.uniform() < 0.7) r = cl;
    r = std::clamp(r, 0.5, 8.0) + rng.uniform(-0.02, 0.02);
    const double z = rng.uniform(-1.3, 1.5);  // floor 1.3 m below the sensor, ceiling 1.5 m above
    const Eigen::Vector3d p_C(r * ca, r * sa, z);
    c.points_B.push_back((R_B_W * p_C).cast<float>());
  }
  return c;
}

const Cloud& cloudOf(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<Cloud>> cache;
  auto& slot = cache[n];
  if (!slot) slot = std::make_unique<Cloud>(makeCloud(n, n));
  return *slot;
}

void BM_Descriptor(benchmark::State& state) {
  const Cloud& c = cloudOf(static_cast<std::size_t>(state.range(0)));
  const DescriptorConfig cfg;
  for (auto _ : state) {
    auto r = makeDescriptor(c.points_B, c.R_W_B, cfg);
    if (!r) throw std::runtime_error(r.error().describe());
    benchmark::DoNotOptimize(r.value().descriptor.ranges().data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["points"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_Descriptor)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMicrosecond);

void BM_FrontierCandidates(benchmark::State& state) {
  const GraphConfig cfg = state.range(0) == 0 ? GraphConfig{} : GraphConfig::paperLiteral();
  std::vector<Descriptor> ds;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    const Cloud c = makeCloud(20'000, seed);
    ds.push_back(makeDescriptor(c.points_B, c.R_W_B, cfg.descriptor).value().descriptor);
  }
  const SectorGeometry geometry(ds.front().size());
  std::size_t i = 0, candidates = 0;
  for (auto _ : state) {
    const CandidateSet s = frontierCandidates(ds[i++ % ds.size()], geometry, Vec3(0, 0, 1), 0.5, cfg.descriptor.height,
                                              cfg.frontier, cfg.visibility);
    candidates += s.candidates.size();
    benchmark::DoNotOptimize(s.candidates.data());
  }
  state.counters["candidates"] = static_cast<double>(candidates) / static_cast<double>(state.iterations());
  state.SetLabel(state.range(0) == 0 ? "default" : "paper-literal");
}
BENCHMARK(BM_FrontierCandidates)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// ---- graphs -------------------------------------------------------------------------------------------------

// A pillar forest: one pillar (radius 0.2 m) per 2 m cell, near the cell's centre, so waypoints on the 2 m grid
// (cell corners) keep at least 0.8 m clearance. Descriptors are cast analytically, one ray per sector centre.
struct Forest {
  static constexpr double kSpacing = 2.0, kRadius = 0.2, kJitter = 0.25;
  Eigen::Vector2d pillar(std::int64_t i, std::int64_t j) const {
    Rng rng(static_cast<std::uint64_t>((i * 73856093) ^ (j * 19349663)) + 7);
    return {(static_cast<double>(i) + 0.5) * kSpacing + rng.uniform(-kJitter, kJitter),
            (static_cast<double>(j) + 0.5) * kSpacing + rng.uniform(-kJitter, kJitter)};
  }
  Descriptor descriptorAt(const Vec3& p, const DescriptorConfig& cfg) const {
    const int n = cfg.sectorCount();
    const double d_max = cfg.d_max;
    std::vector<float> ranges(static_cast<std::size_t>(n), static_cast<float>(d_max));
    const auto lo_i = static_cast<std::int64_t>(std::floor((p.x() - d_max) / kSpacing)) - 1;
    const auto hi_i = static_cast<std::int64_t>(std::floor((p.x() + d_max) / kSpacing)) + 1;
    const auto lo_j = static_cast<std::int64_t>(std::floor((p.y() - d_max) / kSpacing)) - 1;
    const auto hi_j = static_cast<std::int64_t>(std::floor((p.y() + d_max) / kSpacing)) + 1;
    std::vector<Eigen::Vector2d> near;
    for (std::int64_t i = lo_i; i <= hi_i; ++i)
      for (std::int64_t j = lo_j; j <= hi_j; ++j) {
        const Eigen::Vector2d q = pillar(i, j) - p.head<2>();
        if (q.norm() < d_max + kRadius) near.push_back(q);
      }
    for (int s = 0; s < n; ++s) {
      const double a = (s + 0.5) * 2.0 * std::numbers::pi / n;
      const Eigen::Vector2d dir(std::cos(a), std::sin(a));
      double best = d_max;
      for (const Eigen::Vector2d& q : near) {
        const double b = q.dot(dir), c = q.squaredNorm() - kRadius * kRadius;
        const double disc = b * b - c;
        if (disc < 0.0 || b <= 0.0) continue;
        const double t = b - std::sqrt(disc);
        if (t > 0.0) best = std::min(best, t);
      }
      ranges[static_cast<std::size_t>(s)] = static_cast<float>(std::max(best, 0.05));
    }
    return Descriptor::fromRanges(std::move(ranges), static_cast<float>(d_max)).value();
  }
};

constexpr int kFreshFrontiers = 16;  // visited one after another from each copy of the graph

struct GraphFixture {
  std::unique_ptr<TopoGraph> graph;
  std::vector<NodeId> fresh;         // frontiers at the centre, added last, none visited
  std::vector<Vec3> fresh_position;  // where each is visited from
  std::vector<Descriptor> fresh_descriptor;
  int side = 0;  // waypoints per side of the grid
};

// A grid of side x side waypoints at 2 m spacing, each visited in row order (a frontier added at the grid point
// from its visited neighbour, then visited), so every visit also grows candidate frontiers as in flight.
GraphFixture buildGraph(std::size_t target_nodes) {
  const Forest forest;
  GraphFixture fx;
  const GraphConfig cfg;
  fx.graph = std::make_unique<TopoGraph>(TopoGraph::create(cfg).value());
  TopoGraph& g = *fx.graph;
  // About 2.3 nodes per waypoint (the waypoint and the frontiers it leaves); found by building once.
  fx.side = std::max(3, static_cast<int>(std::lround(std::sqrt(static_cast<double>(target_nodes) / 2.3))));
  const int side = fx.side;
  std::vector<NodeId> at(static_cast<std::size_t>(side * side));
  auto pos = [](int i, int j) { return Vec3(i * Forest::kSpacing, j * Forest::kSpacing, 1.0); };
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const Vec3 p = pos(i, j);
      const Descriptor D = forest.descriptorAt(p, cfg.descriptor);
      NodeId id;
      if (i == 0 && j == 0) {
        id = g.addStart(p, D).value().waypoint;
      } else {
        const NodeId parent =
            i > 0 ? at[static_cast<std::size_t>(j * side + i - 1)] : at[static_cast<std::size_t>((j - 1) * side + i)];
        id = g.addFrontier(p, parent).value();
        if (!g.visit(id, p, D)) throw std::runtime_error("grid visit refused");
      }
      at[static_cast<std::size_t>(j * side + i)] = id;
    }
  // Fresh frontiers between the central waypoints, as a visit would have left them.
  const int c = side / 2;
  for (int k = 0; k < kFreshFrontiers; ++k) {
    const int i = c - 2 + k % 4, j = c - 2 + k / 4;
    const Vec3 p = pos(i, j) + Vec3(1.0, 0.0, 0.0);
    fx.fresh.push_back(g.addFrontier(p, at[static_cast<std::size_t>(j * side + i)]).value());
    fx.fresh_position.push_back(p);
    fx.fresh_descriptor.push_back(forest.descriptorAt(p, cfg.descriptor));
  }
  return fx;
}

const GraphFixture& graphOf(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<GraphFixture>> cache;
  auto& slot = cache[n];
  if (!slot) slot = std::make_unique<GraphFixture>(buildGraph(n));
  return *slot;
}

void BM_Visit(benchmark::State& state) {
#ifdef OMNITOPO_CHECKED
  if (state.range(0) > 1000) {
    state.SkipWithError("checked build: every visit runs O(N) invariant checks; use ci/build.sh release");
    return;
  }
#endif
  const GraphFixture& fx = graphOf(static_cast<std::size_t>(state.range(0)));
  std::unique_ptr<TopoGraph> g;  // not std::optional: g++ 12 -O3 warns (falsely) of an uninitialised hash table
  std::size_t k = kFreshFrontiers, added = 0;
  for (auto _ : state) {
    if (k == kFreshFrontiers) {  // a fresh copy every kFreshFrontiers visits, outside the timing
      state.PauseTiming();
      g.reset();
      g = std::make_unique<TopoGraph>(*fx.graph);
      k = 0;
      state.ResumeTiming();
    }
    auto r = g->visit(fx.fresh[k], fx.fresh_position[k], fx.fresh_descriptor[k]);
    if (!r) throw std::runtime_error(r.error().describe());
    added += r.value().added.size();
    ++k;
  }
  state.counters["nodes"] = static_cast<double>(fx.graph->nodeCount());
  state.counters["waypoints"] = static_cast<double>(fx.graph->waypointCount());
  state.counters["bytes"] = static_cast<double>(fx.graph->bytes());
  state.counters["added"] = static_cast<double>(added) / static_cast<double>(state.iterations());
}
// Iterations fixed at a multiple of kFreshFrontiers: copies of the 10^5-node graph are paused but not free.
BENCHMARK(BM_Visit)
    ->Arg(100)
    ->Arg(1'000)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Iterations(kFreshFrontiers * 40)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
