#include "omnitopo/app/explore/depth_source.h"

#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>
#include <opencv2/core/utility.hpp>

#include "omnitopo/harness/clock.h"
#include "omnitopo/perception/itbt_config.h"
#include "omnitopo/perception/kalibr_camchain.h"
#include "omnitopo/perception/scaled_model.h"

namespace omnitopo::explore {

namespace {

class RaycastDepth final : public DepthSource {
 public:
  explicit RaycastDepth(const sim::SensorConfig& cfg) : sensor_(cfg) {}
  Frame capture(const sim::GroundTruth& gt, const Eigen::Isometry3d& T_W_B, double stamp_s,
                sim::CoverageTracker* tracker) override {
    return sensor_.capture(gt, T_W_B, stamp_s, tracker);
  }
  std::uint64_t frameIndex() const override { return sensor_.frameIndex(); }
  void resumeAt(std::uint64_t i) override { sensor_.resumeAt(i); }

 private:
  sim::DepthSensor sensor_;
};

class StereoDepth final : public DepthSource {
 public:
  StereoDepth(const sim::SensorConfig& sensor, sim::CameraRenderer renderer, perception::DepthPipeline pipeline,
              const perception::SgbmConfig& sgbm)
      : coverage_rays_(sensor), renderer_(std::move(renderer)), pipeline_(std::move(pipeline)), sgbm_(sgbm) {}

  Frame capture(const sim::GroundTruth& gt, const Eigen::Isometry3d& T_W_B, double stamp_s,
                sim::CoverageTracker* tracker) override {
    const std::uint64_t index = coverage_rays_.frameIndex();
    // The ray-cast frame scores coverage and carries the (possibly perturbed) pose; its points are replaced.
    Frame frame = coverage_rays_.capture(gt, T_W_B, stamp_s, tracker);
    const double t0 = harness::steadySeconds();
    const sim::RenderedFrame images = renderer_.render(gt, T_W_B, index);
    const double t1 = harness::steadySeconds();
    perception::DepthFrame depth = pipeline_.process(images.images, sgbm_);
    const double t2 = harness::steadySeconds();
    frame.points_B = std::move(depth.points_B);
    ++stats_.frames;
    stats_.render_s += t1 - t0;
    stats_.pipeline_s += t2 - t1;
    stats_.points += static_cast<double>(frame.points_B.size());
    for (const perception::PairReport& p : depth.pairs) stats_.counts += p.counts;
    return frame;
  }
  DepthStats stats() const override { return stats_; }
  std::uint64_t frameIndex() const override { return coverage_rays_.frameIndex(); }
  void resumeAt(std::uint64_t i) override { coverage_rays_.resumeAt(i); }

 private:
  sim::DepthSensor coverage_rays_;
  sim::CameraRenderer renderer_;
  perception::DepthPipeline pipeline_;
  perception::SgbmMatcher sgbm_;
  DepthStats stats_;
};

}  // namespace

perception::DepthPipelineConfig defaultStereoPipeline() {
  perception::DepthPipelineConfig c;
  c.confidence.point_step = 2;
  return c;
}

Status StereoDepthConfig::validate() const {
  if (!(max_fov_deg > 0.0 && max_fov_deg <= 360.0)) return Error{"must be in (0, 360] degrees", "max_fov_deg"};
  if (!(render_scale > 0.0 && render_scale <= 4.0)) return Error{"must be in (0, 4]", "render_scale"};
  if (opencv_threads < 1 || opencv_threads > 64) return Error{"must be 1 to 64", "opencv_threads"};
  if (Status s = render.validate(); !s) return Error{s.error().message, "render." + s.error().where};
  if (Status s = pipeline.validate(); !s) return Error{s.error().message, "pipeline." + s.error().where};
  perception::SgbmConfig matcher = sgbm;
  matcher.num_disparities = 16;  // the pipeline sets it
  if (Status s = matcher.validate(); !s) return Error{s.error().message, "sgbm." + s.error().where};
  return Ok{};
}

Status DepthConfig::validate() const {
  // The stereo keys are checked whichever source flies: a bad value in a file is refused, not kept for later.
  if (Status s = stereo.validate(); !s) return Error{s.error().message, "stereo." + s.error().where};
  return Ok{};
}

Result<perception::Rig> loadRig(const std::string& path, double max_fov_deg) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open the calibration file", path};
  std::ostringstream os;
  os << in.rdbuf();
  const std::string text = os.str();
  bool itbt = false;
  try {
    const YAML::Node root = YAML::Load(text);
    itbt = root.IsMap() && root["cameras"];
  } catch (const YAML::Exception&) {
    // Malformed: the Kalibr reader below names the line.
  }
  if (itbt) return perception::parseItbtConfig(text, path);
  perception::KalibrReadOptions o;
  o.max_fov_deg = max_fov_deg;
  return perception::parseKalibrCamchain(text, path, o);
}

Result<std::unique_ptr<DepthSource>> makeDepthSource(const DepthConfig& cfg, const sim::SensorConfig& sensor) {
  if (Status s = cfg.validate(); !s) return s.error();
  if (cfg.source == DepthKind::Raycast) return std::unique_ptr<DepthSource>(new RaycastDepth(sensor));
  const StereoDepthConfig& st = cfg.stereo;
  if (st.rig.empty()) return Error{"no calibration file for the stereo rig", "stereo.rig"};
  Result<perception::Rig> rig = loadRig(st.rig, st.max_fov_deg);
  if (!rig) return rig.error();
  Result<perception::Rig> rendered = perception::scaledRig(rig.value(), st.render_scale);
  if (!rendered) return Error{rendered.error().message, "stereo.render_scale (" + rendered.error().where + ")"};
  Result<sim::CameraRenderer> renderer = sim::CameraRenderer::create(rendered.value(), st.render);
  if (!renderer) return Error{renderer.error().message, "stereo.render." + renderer.error().where};
  perception::DepthPipelineConfig pc = st.pipeline;
  pc.confidence.max_range = sensor.d_max;  // the planner reads nothing beyond the sensor's range
  Result<perception::DepthPipeline> pipeline = perception::DepthPipeline::build(rendered.value(), pc);
  if (!pipeline) return Error{pipeline.error().message, "stereo.pipeline." + pipeline.error().where};
  perception::SgbmConfig sgbm = st.sgbm;
  sgbm.num_disparities = pipeline.value().numDisparities();
  cv::setNumThreads(st.opencv_threads);
  sim::SensorConfig rays = sensor;
  rays.noise = false;  // only its noise-free rays are used (coverage); the points come from stereo
  return std::unique_ptr<DepthSource>(
      new StereoDepth(rays, std::move(renderer.value()), std::move(pipeline.value()), sgbm));
}

}  // namespace omnitopo::explore
