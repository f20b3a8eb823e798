// Perception timings (prints figures, asserts nothing about time):
//  - the whole pipeline (four pairs at 320 x 240: prepare, remap, SGBM, filter, fusion) per frame, per stage, on
//    the OmniNxt rig rendered in maze_6x6 and on the real ITBT frames, with 1 and 2 OpenCV threads;
//  - rendering the four OmniNxt cameras at 1/4, 1/2 and the full 1280 x 720;
//  - building the remap tables.
// Besides wall time each benchmark reports the process CPU time per frame (cpu_ms_per_frame, all threads): on a
// machine that other jobs load, wall time is inflated and CPU time is the better estimate of a quiet machine's.
#include <time.h>

#include <chrono>

#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bench/perception/rendered_scenes.h"
#include "omnitopo/perception/depth_pipeline.h"
#include "omnitopo/perception/sgbm_matcher.h"
#include "omnitopo/sim/camera_renderer.h"

namespace omnitopo::bench_perception {
namespace {

class SteadyClock final : public perception::Clock {
 public:
  double seconds() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
};

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

const Scene& maze() {
  static const Scene s = loadScene("maze_6x6.yaml", 1);
  return s;
}

/// The rendered OmniNxt frame (half resolution, 640 x 360) at a free pose of maze_6x6.
const std::vector<cv::Mat>& renderedFrame() {
  static const std::vector<cv::Mat> images = [] {
    const sim::CameraRenderer r = sim::CameraRenderer::create(omninxtRig(0.5), {}).value();
    return r.render(maze().gt, freePoses(maze(), 1, 0.3, 5).front(), 0).images;
  }();
  return images;
}

std::vector<cv::Mat> itbtFrame(int i) {
  std::vector<cv::Mat> out;
  for (int c = 1; c <= 4; ++c)
    out.push_back(
        cv::imread(dataPath("fisheye/itbt_sample/cam" + std::to_string(c) + "/0000" + std::to_string(i) + ".png"),
                   cv::IMREAD_GRAYSCALE));
  return out;
}

void runPipeline(benchmark::State& state, const perception::Rig& rig, const std::vector<cv::Mat>& images) {
  cv::setNumThreads(static_cast<int>(state.range(0)));
  const perception::DepthPipeline pipe = perception::DepthPipeline::build(rig, {}).value();
  perception::SgbmConfig sc;
  sc.num_disparities = pipe.numDisparities();
  perception::SgbmMatcher sgbm(sc);
  const SteadyClock clock;
  perception::StageTimes sum;
  std::size_t points = 0, frames = 0;
  const double cpu0 = processCpuSeconds();
  for (auto _ : state) {
    const perception::DepthFrame f = pipe.process(images, sgbm, &clock);
    sum.prepare_s += f.times.prepare_s;
    sum.remap_s += f.times.remap_s;
    sum.match_s += f.times.match_s;
    sum.filter_s += f.times.filter_s;
    sum.fuse_s += f.times.fuse_s;
    points = f.points_B.size();
    ++frames;
  }
  const double cpu = processCpuSeconds() - cpu0;
  const double n = static_cast<double>(frames);
  state.counters["prepare_ms"] = 1e3 * sum.prepare_s / n;
  state.counters["remap_ms"] = 1e3 * sum.remap_s / n;
  state.counters["match_ms"] = 1e3 * sum.match_s / n;
  state.counters["filter_ms"] = 1e3 * sum.filter_s / n;
  state.counters["fuse_ms"] = 1e3 * sum.fuse_s / n;
  state.counters["wall_ms_per_frame"] = 1e3 * sum.total() / n;
  state.counters["fps_wall"] = n / sum.total();
  state.counters["cpu_ms_per_frame"] = 1e3 * cpu / n;
  state.counters["points"] = static_cast<double>(points);
  state.counters["disparities"] = sc.num_disparities;
  cv::setNumThreads(1);
}

void BM_PipelineRenderedOmniNxt(benchmark::State& state) { runPipeline(state, omninxtRig(0.5), renderedFrame()); }
BENCHMARK(BM_PipelineRenderedOmniNxt)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// The prepare stage converts and pyramids the 1600 x 1532 ITBT images (2.4 Mpx each, to pyramid level 2 or 3);
// ITBT's 0.29 m pairs also match 128 disparities where OmniNxt's match 64.
void BM_PipelineItbt(benchmark::State& state) { runPipeline(state, itbtRig(), itbtFrame(1)); }
BENCHMARK(BM_PipelineItbt)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_RenderOmniNxt(benchmark::State& state) {
  const double scale = 1.0 / static_cast<double>(state.range(0));
  const sim::CameraRenderer r = sim::CameraRenderer::create(omninxtRig(scale), {}).value();
  const Eigen::Isometry3d T = freePoses(maze(), 1, 0.3, 5).front();
  std::uint64_t i = 0;
  const double cpu0 = processCpuSeconds();
  for (auto _ : state) benchmark::DoNotOptimize(r.render(maze().gt, T, i++).images.size());
  state.counters["cpu_ms_per_frame"] = 1e3 * (processCpuSeconds() - cpu0) / static_cast<double>(i);
  state.counters["width"] = r.rig().cameras[0].model->imageSize().width;
  state.counters["height"] = r.rig().cameras[0].model->imageSize().height;
}
BENCHMARK(BM_RenderOmniNxt)->Arg(4)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

void BM_BuildRemapTables(benchmark::State& state) {
  const perception::Rig rig = omninxtRig(0.5);
  for (auto _ : state) benchmark::DoNotOptimize(perception::DepthPipeline::build(rig, {}).value().pairs().size());
}
BENCHMARK(BM_BuildRemapTables)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace omnitopo::bench_perception

BENCHMARK_MAIN();
