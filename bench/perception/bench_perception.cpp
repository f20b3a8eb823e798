// Perception figures on the real ITBT frames (data/fisheye/itbt_sample): the whole pipeline (four pairs at
// 320 x 240: remap, SGBM, filter, fusion) per frame with per-stage times, SGBM with the two-way left-right
// check, and building the remap tables. Prints figures; asserts nothing about time.
#include <chrono>
#include <fstream>
#include <sstream>

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include "omnitopo/perception/depth_pipeline.h"
#include "omnitopo/perception/itbt_config.h"
#include "omnitopo/perception/sgbm_matcher.h"

namespace omnitopo::perception {
namespace {

class SteadyClock final : public Clock {
 public:
  double seconds() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
};

std::string dataPath(const std::string& rel) { return std::string(OMNITOPO_DATA_DIR) + "/fisheye/itbt_sample/" + rel; }

const Rig& itbt() {
  static const Rig rig = [] {
    std::ifstream in(dataPath("config.yaml"));
    std::ostringstream os;
    os << in.rdbuf();
    return parseItbtConfig(os.str(), "config.yaml").value();
  }();
  return rig;
}

std::vector<cv::Mat> frame(int i) {
  std::vector<cv::Mat> out;
  for (int c = 1; c <= 4; ++c)
    out.push_back(
        cv::imread(dataPath("cam" + std::to_string(c) + "/0000" + std::to_string(i) + ".png"), cv::IMREAD_GRAYSCALE));
  return out;
}

void runPipeline(benchmark::State& state, bool two_way) {
  DepthPipelineConfig cfg;
  cfg.confidence.two_way_check = two_way;
  // The ITBT baseline is 0.29 m: reaching the default 0.2 m would take 208 disparities, and SGBM gives no depth
  // in the first num_disparities columns of a 320 px view. 0.6 m takes 80 (OmniNxt's 0.14 m reaches 0.3 m with 64).
  cfg.confidence.min_range = 0.6;
  const DepthPipeline pipe = DepthPipeline::build(itbt(), cfg).value();
  SgbmConfig sc;
  sc.num_disparities = pipe.numDisparities();
  sc.disp12_max_diff = two_way ? -1 : 1;
  SgbmMatcher sgbm(sc);
  const std::vector<cv::Mat> images = frame(1);
  const SteadyClock clock;
  StageTimes sum;
  std::size_t points = 0, frames = 0;
  for (auto _ : state) {
    const DepthFrame f = pipe.process(images, sgbm, &clock);
    sum.prepare_s += f.times.prepare_s;
    sum.remap_s += f.times.remap_s;
    sum.match_s += f.times.match_s;
    sum.filter_s += f.times.filter_s;
    sum.fuse_s += f.times.fuse_s;
    points = f.points_B.size();
    ++frames;
  }
  const double n = static_cast<double>(frames);
  state.counters["prepare_ms"] = 1e3 * sum.prepare_s / n;
  state.counters["remap_ms"] = 1e3 * sum.remap_s / n;
  state.counters["match_ms"] = 1e3 * sum.match_s / n;
  state.counters["filter_ms"] = 1e3 * sum.filter_s / n;
  state.counters["fuse_ms"] = 1e3 * sum.fuse_s / n;
  state.counters["pairs_ms"] = 1e3 * (sum.total() - sum.prepare_s) / n;
  state.counters["fps_pairs"] = n / (sum.total() - sum.prepare_s);
  state.counters["points"] = static_cast<double>(points);
  state.counters["disparities"] = sc.num_disparities;
}

// The prepare stage converts and pyramids the 1600 x 1532 ITBT images (2.4 Mpx each); a 1280 x 720 OmniNxt or
// a rendered frame costs far less, so fps_pairs (remap, match, filter, fuse) is the 320 x 240 pipeline's rate.
void BM_PipelineItbtSgbmCheck(benchmark::State& state) { runPipeline(state, false); }
BENCHMARK(BM_PipelineItbtSgbmCheck)->Unit(benchmark::kMillisecond)->MinTime(3.0);
void BM_PipelineItbtTwoWayCheck(benchmark::State& state) { runPipeline(state, true); }
BENCHMARK(BM_PipelineItbtTwoWayCheck)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_BuildRemapTables(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(DepthPipeline::build(itbt(), DepthPipelineConfig{}).value().pairs().size());
}
BENCHMARK(BM_BuildRemapTables)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace omnitopo::perception

BENCHMARK_MAIN();
