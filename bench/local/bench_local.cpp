// bench_local: the local planner per call on realistic frames (DepthSensor, noise on, on the built-in forest and
// tunnel and on the data folder's darpa_tunnel), both backends. Prints figures; asserts nothing. Release flavour.
//   BM_Plan/<world>/<backend>    one LocalPlanner::plan per problem, every call a new goal (no fast path): a
//                                start in free space, a guide of two legs clear in the ground truth (like graph
//                                edges), at rest or at 1 m/s along the first leg
//   BM_Flight/<world>/<backend>  a flight: plan, advance 0.1 s along the trajectory, capture, plan again (the
//                                fast path keeps a plan that still passes the certificate)
//   BM_GridBuild/<world>         LocalGrid::build alone
// Counters: medians over the calls (ms of thread CPU time), success (certified without fallback), mean
// iterations and final cost, fraction of calls that needed RRT-Connect or took the fast path.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "omnitopo/planner/local/local_planner.h"
#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/sensor.h"
#include "omnitopo/sim/world_source.h"

namespace {

using namespace omnitopo;
using namespace omnitopo::planner;

// The planner's stage times in thread CPU seconds: the machine is shared, and wall time counts the others too.
double now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Problem {
  Frame frame;
  VehicleState state;
  std::vector<Vec3> guide;
};

struct Scene {
  sim::World world;
  sim::GroundTruth truth;
  std::vector<Problem> problems;
};

bool clearLeg(const sim::GroundTruth& gt, const Vec3& a, const Vec3& b) {
  for (int i = 0; i <= 40; ++i)
    if (!gt.isSphereFree(a + (b - a) * (i / 40.0), 0.3)) return false;
  return true;
}

// Problems from a seeded generator: the same on every run.
const Scene& scene(const std::string& name) {
  static std::map<std::string, Scene> scenes;
  auto it = scenes.find(name);
  if (it != scenes.end()) return it->second;
  // A name ending in .yaml is a world of the data folder: $OMNITOPO_DATA_DIR when set and not empty, else
  // the one this build was configured with (as `omnitopo bench` takes it).
  const char* env = std::getenv("OMNITOPO_DATA_DIR");
  const std::string data = env && *env ? env : OMNITOPO_DATA_DIR;
  const std::string source =
      name.size() > 5 && name.substr(name.size() - 5) == ".yaml" ? data + "/worlds/" + name : name;
  sim::World world = sim::makeWorld(source, 1).value();
  sim::GroundTruth truth = sim::GroundTruth::build(world).value();
  Scene s{std::move(world), std::move(truth), {}};
  sim::DepthSensor sensor(sim::SensorConfig{});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 lo = s.world.bounds.min, hi = s.world.bounds.max;
  auto leg = [&](const Vec3& from) {
    for (int tries = 0; tries < 50; ++tries) {
      const double yaw = 2 * M_PI * u(rng), L = 1.5 + u(rng);
      const Vec3 to = from + L * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
      if (s.truth.isSphereFree(to, 0.4) && clearLeg(s.truth, from, to)) return std::optional<Vec3>(to);
    }
    return std::optional<Vec3>();
  };
  // Starts the vehicle can reach from the world's. A scanned world's box also holds open space the scan does not
  // close: its problems keep frames as full as those of an exploration flight in it (darpa_tunnel's median frame
  // there has about 10,000 points).
  const sim::ReachableSet reach = sim::computeReachable(s.truth, s.world.start).value();
  const std::size_t min_points = source == name ? 0 : 5000;
  while (s.problems.size() < 40) {
    const Vec3 p(lo.x() + (hi.x() - lo.x()) * u(rng), lo.y() + (hi.y() - lo.y()) * u(rng),
                 lo.z() + 0.8 + (hi.z() - lo.z() - 1.6) * u(rng));
    if (!s.truth.isSphereFree(p, 0.5) || !reach.centres.test(s.truth.index(s.truth.cellOf(p)))) continue;
    const auto via = leg(p);
    if (!via) continue;
    const auto goal = leg(*via);
    if (!goal) continue;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = p;
    Problem pr{sensor.capture(s.truth, T, static_cast<double>(s.problems.size())), {}, {p, *via, *goal}};
    if (pr.frame.points_B.size() < min_points) continue;
    pr.state.t = pr.frame.stamp_s;
    pr.state.p = p;
    if (s.problems.size() % 2 == 1) pr.state.v = (*via - p).normalized();
    s.problems.push_back(pr);
  }
  return scenes.emplace(name, std::move(s)).first->second;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

LocalPlanner makePlanner(trajopt::Backend backend) {
  LocalPlannerConfig cfg;
  cfg.backend = backend;
  return LocalPlanner::create(cfg, VehicleLimits{}, &now).value();
}

struct Tally {
  std::vector<double> total, grid, plan, field, optimise;
  double ok = 0, iterations = 0, cost = 0, rrt = 0, fast = 0, calls = 0;
  void add(const LocalPlan& p) {
    total.push_back(p.stats.total_ms);
    grid.push_back(p.stats.grid_ms);
    plan.push_back(p.stats.total_ms - p.stats.grid_ms);
    field.push_back(p.stats.field_ms);
    optimise.push_back(p.stats.optimise_ms);
    ok += p.certificate.ok && !p.stats.failed ? 1 : 0;
    iterations += p.stats.optimiser_iterations;
    cost += p.stats.cost;
    rrt += p.stats.used_rrt ? 1 : 0;
    fast += p.stats.fast_path ? 1 : 0;
    calls += 1;
  }
  void report(benchmark::State& state) const {
    state.counters["total_ms"] = median(total);
    state.counters["grid_ms"] = median(grid);
    state.counters["plan_ms"] = median(plan);
    state.counters["field_ms"] = median(field);
    state.counters["optimise_ms"] = median(optimise);
    state.counters["success"] = ok / calls;
    state.counters["iterations"] = iterations / calls;
    state.counters["cost"] = cost / calls;
    state.counters["rrt"] = rrt / calls;
    state.counters["fast"] = fast / calls;
    state.counters["calls"] = calls;
  }
};

void BM_Plan(benchmark::State& state, const std::string& world, trajopt::Backend backend) {
  const Scene& s = scene(world);
  LocalPlanner lp = makePlanner(backend);
  Tally tally;
  std::size_t i = 0;
  for (auto _ : state) {
    const Problem& p = s.problems[i++ % s.problems.size()];
    const auto r = lp.plan(p.frame, p.state, p.guide, true);
    tally.add(r.value());
  }
  tally.report(state);
}

void BM_Flight(benchmark::State& state, const std::string& world, trajopt::Backend backend) {
  const Scene& s = scene(world);
  sim::DepthSensor sensor(sim::SensorConfig{});
  Tally tally;
  std::size_t i = 0;
  for (auto _ : state) {
    const Problem& p = s.problems[i++ % s.problems.size()];
    LocalPlanner lp = makePlanner(backend);
    VehicleState st = p.state;
    Frame frame = p.frame;
    for (int step = 0; step < 30; ++step) {
      const LocalPlan plan = lp.plan(frame, st, p.guide, true).value();
      tally.add(plan);
      const double t = st.t + 0.1;
      if (t >= plan.trajectory.endTime()) break;
      st = {t, plan.trajectory.position(t), plan.trajectory.velocity(t), plan.trajectory.acceleration(t)};
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = st.p;
      frame = sensor.capture(s.truth, T, t);
    }
  }
  tally.report(state);
}

void BM_GridBuild(benchmark::State& state, const std::string& world) {
  const Scene& s = scene(world);
  LocalGrid grid = LocalGrid::create(LocalGridConfig{}, VehicleLimits{}.radius).value();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(grid.build(s.problems[i++ % s.problems.size()].frame).ok());
  state.counters["bytes"] = static_cast<double>(grid.bytes());
  state.counters["points"] = static_cast<double>(s.problems.front().frame.points_B.size());
}

}  // namespace

BENCHMARK_CAPTURE(BM_GridBuild, forest, std::string("forest"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GridBuild, tunnel, std::string("tunnel"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GridBuild, darpa_tunnel, std::string("darpa_tunnel.yaml"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, forest_nlopt, std::string("forest"), trajopt::Backend::NLopt)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(80);
BENCHMARK_CAPTURE(BM_Plan, tunnel_nlopt, std::string("tunnel"), trajopt::Backend::NLopt)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(80);
BENCHMARK_CAPTURE(BM_Plan, forest_ipopt, std::string("forest"), trajopt::Backend::Ipopt)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(40);
BENCHMARK_CAPTURE(BM_Plan, tunnel_ipopt, std::string("tunnel"), trajopt::Backend::Ipopt)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(40);
BENCHMARK_CAPTURE(BM_Flight, forest_nlopt, std::string("forest"), trajopt::Backend::NLopt)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_Flight, tunnel_nlopt, std::string("tunnel"), trajopt::Backend::NLopt)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_Flight, darpa_tunnel_nlopt, std::string("darpa_tunnel.yaml"), trajopt::Backend::NLopt)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_Flight, forest_ipopt, std::string("forest"), trajopt::Backend::Ipopt)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);

BENCHMARK_MAIN();
