// Simulator figures: ground truth build, ray casting, one sensor frame, one coverage update (tunnel, 0.1 m).
#include <benchmark/benchmark.h>

#include "omnitopo/sim/builtin_worlds.h"
#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/sensor.h"

namespace omnitopo::sim {
namespace {

const World& tunnel() {
  static const World w = makeBuiltinWorld("tunnel", 1).value();
  return w;
}
const GroundTruth& tunnelTruth() {
  static const GroundTruth gt = GroundTruth::build(tunnel()).value();
  return gt;
}

Eigen::Isometry3d startPose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = tunnel().start;
  return T;
}

void BM_BuildTunnelGroundTruth(benchmark::State& state) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    const GroundTruth gt = GroundTruth::build(tunnel()).value();
    bytes = gt.memoryBytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_BuildTunnelGroundTruth)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_ReachableTunnel(benchmark::State& state) {
  const GroundTruth& gt = tunnelTruth();
  for (auto _ : state) benchmark::DoNotOptimize(computeReachable(gt, tunnel().start, 0.15).value().volume.count());
}
BENCHMARK(BM_ReachableTunnel)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_CastRay5m(benchmark::State& state) {
  const GroundTruth& gt = tunnelTruth();
  const std::vector<Vec3> dirs = rayDirections(SensorConfig{});
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gt.castRay(tunnel().start, dirs[i], 5.0));
    i = (i + 1) % dirs.size();
  }
}
BENCHMARK(BM_CastRay5m);

void BM_SensorFrame(benchmark::State& state) {
  const GroundTruth& gt = tunnelTruth();
  DepthSensor sensor(SensorConfig{});
  std::size_t points = 0;
  for (auto _ : state) points = sensor.capture(gt, startPose(), 0.0).points_B.size();
  state.counters["rays"] = static_cast<double>(sensor.directionsB().size());
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_SensorFrame)->Unit(benchmark::kMillisecond);

void BM_SensorFrameWithCoverage(benchmark::State& state) {
  const GroundTruth& gt = tunnelTruth();
  CoverageTracker tracker(gt, computeReachable(gt, tunnel().start, 0.15).value());
  DepthSensor sensor(SensorConfig{});
  for (auto _ : state) benchmark::DoNotOptimize(sensor.capture(gt, startPose(), 0.0, &tracker).points_B.size());
  state.counters["coverage"] = tracker.coverage();
}
BENCHMARK(BM_SensorFrameWithCoverage)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace omnitopo::sim

BENCHMARK_MAIN();
