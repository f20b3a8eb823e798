#include "omnitopo/app/depth/depth_run.h"

#include <filesystem>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "omnitopo/app/explore/depth_source.h"
#include "omnitopo/harness/clock.h"

namespace omnitopo::depth {

namespace {

class SteadyClock final : public perception::Clock {
 public:
  double seconds() const override { return harness::steadySeconds(); }
};

nlohmann::json countsJson(const perception::PixelCounts& c) {
  return {{"outside_view", c.outside_view}, {"no_match", c.no_match},         {"left_right", c.left_right},
          {"low_texture", c.low_texture},   {"out_of_range", c.out_of_range}, {"kept", c.kept}};
}

}  // namespace

Result<nlohmann::json> runDepth(const DepthRunOptions& o) {
  if (Status s = o.panorama.validate(); !s) return Error{s.error().message, "panorama." + s.error().where};
  if (o.opencv_threads < 1 || o.opencv_threads > 64) return Error{"must be 1 to 64", "opencv_threads"};
  Result<perception::Rig> rig = explore::loadRig(o.rig, o.max_fov_deg);
  if (!rig) return rig.error();
  const std::size_t n = rig.value().cameras.size();
  if (o.images.size() != n)
    return Error{"the rig has " + std::to_string(n) + " cameras but " + std::to_string(o.images.size()) +
                     " images were given (one per camera, in the calibration's order; - for a missing one)",
                 "images"};
  std::vector<cv::Mat> images(n);
  std::vector<std::string> decode_errors(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (o.images[i] == "-") continue;
    if (!std::filesystem::is_regular_file(o.images[i])) return Error{"no such image file", o.images[i]};
    images[i] = cv::imread(o.images[i], cv::IMREAD_UNCHANGED);
    if (images[i].empty()) decode_errors[i] = o.images[i] + ": not an image OpenCV can decode";
  }
  Result<perception::DepthPipeline> pipe = perception::DepthPipeline::build(rig.value(), o.pipeline);
  if (!pipe) return Error{pipe.error().message, "pipeline." + pipe.error().where};
  perception::SgbmConfig sc = o.sgbm;
  sc.num_disparities = pipe.value().numDisparities();
  if (Status s = sc.validate(); !s) return Error{s.error().message, "sgbm." + s.error().where};
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) return Error{"cannot create the output folder: " + ec.message(), o.out_dir};

  cv::setNumThreads(o.opencv_threads);
  perception::SgbmMatcher sgbm(sc);
  const SteadyClock clock;
  const perception::DepthFrame f = pipe.value().process(images, sgbm, &clock);

  nlohmann::json j;
  j["rig"] = o.rig;
  j["body_frame"] = rig.value().body_frame;
  j["points"] = f.points_B.size();
  j["num_disparities"] = pipe.value().numDisparities();
  j["min_depth_m"] = pipe.value().minDepth();
  j["range_m"] = {o.pipeline.confidence.min_range, o.pipeline.confidence.max_range};
  j["degraded"] = f.degraded();
  for (std::size_t i = 0; i < n; ++i) {
    const perception::CameraReport& c = f.cameras[i];
    j["cameras"].push_back({{"name", rig.value().cameras[i].name},
                            {"image", o.images[i]},
                            {"state", perception::imageStateName(c.state)},
                            {"message", decode_errors[i].empty() ? c.message : decode_errors[i]}});
  }
  for (const perception::PairReport& p : f.pairs)
    j["pairs"].push_back({{"left", rig.value().cameras[p.left].name},
                          {"right", rig.value().cameras[p.right].name},
                          {"ran", p.ran},
                          {"points", p.points},
                          {"pixels", countsJson(p.counts)}});
  j["blind_azimuth_deg"] = nlohmann::json::array();
  for (const perception::AzimuthInterval& b : f.blind) j["blind_azimuth_deg"].push_back({b.from_deg, b.to_deg});
  j["times_ms"] = {{"prepare", 1e3 * f.times.prepare_s}, {"remap", 1e3 * f.times.remap_s},
                   {"match", 1e3 * f.times.match_s},     {"filter", 1e3 * f.times.filter_s},
                   {"fuse", 1e3 * f.times.fuse_s},       {"total", 1e3 * f.times.total()}};

  const std::filesystem::path dir(o.out_dir);
  std::vector<std::string> written;
  auto put = [&](const std::string& name, const std::string& bytes) -> Status {
    const std::string path = (dir / name).string();
    if (Status s = writeFile(path, bytes); !s) return s;
    written.push_back(path);
    return Ok{};
  };
  if (o.pcd)
    if (Status s = put("cloud.pcd", pcdBytes(f.points_B, f.camera_id)); !s) return s.error();
  if (o.ply)
    if (Status s = put("cloud.ply", plyBytes(f.points_B, f.camera_id)); !s) return s.error();
  const cv::Mat pano = rangePanorama(f.points_B, o.panorama);
  for (const auto& [name, image] :
       {std::pair<std::string, cv::Mat>{"depth_panorama.png", colourPanorama(pano, o.pipeline.confidence.max_range)},
        std::pair<std::string, cv::Mat>{"depth_panorama_mm.png", millimetrePanorama(pano)}}) {
    const std::string path = (dir / name).string();
    if (!cv::imwrite(path, image)) return Error{"cannot write the image", path};
    written.push_back(path);
  }
  j["panorama"] = {{"deg_per_px", o.panorama.deg_per_px},
                   {"elevation_deg", {o.panorama.el_min_deg, o.panorama.el_max_deg}},
                   {"columns", "azimuth 180 - (u + 0.5) deg_per_px, counter-clockwise from body x about body z"}};
  const std::string json_path = (dir / "depth.json").string();
  written.push_back(json_path);
  j["files"] = written;
  if (Status s = writeFile(json_path, j.dump(2) + "\n"); !s) return s.error();
  return j;
}

}  // namespace omnitopo::depth
