#include "omnitopo/app/cli/depth_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "omnitopo/app/depth/depth_run.h"

namespace omnitopo::cli {

namespace {

struct DepthOptions {
  depth::DepthRunOptions run;
  std::string format = "both";
};

void runDepthCommand(DepthOptions o) {
  o.run.pcd = o.format != "ply";
  o.run.ply = o.format != "pcd";
  const Result<nlohmann::json> r = depth::runDepth(o.run);
  if (!r.ok()) {
    std::fprintf(stderr, "omnitopo depth: %s\n", r.error().describe().c_str());
    std::exit(1);
  }
  const nlohmann::json& j = r.value();
  for (const auto& c : j["cameras"])
    if (c["state"] != "ok")
      std::fprintf(stderr, "omnitopo depth: camera %s (%s): %s, %s\n", c["name"].get<std::string>().c_str(),
                   c["image"].get<std::string>().c_str(), c["state"].get<std::string>().c_str(),
                   c["message"].get<std::string>().c_str());
  for (const auto& b : j["blind_azimuth_deg"])
    std::fprintf(stderr, "omnitopo depth: blind from azimuth %.0f to %.0f degrees\n", b[0].get<double>(),
                 b[1].get<double>());
  std::printf("%zu points from %zu of %zu pairs (%d disparities, nearest depth %.2f m), %.1f ms -> %s\n",
              j["points"].get<std::size_t>(),
              static_cast<std::size_t>(std::count_if(j["pairs"].begin(), j["pairs"].end(),
                                                     [](const nlohmann::json& p) { return p["ran"].get<bool>(); })),
              j["pairs"].size(), j["num_disparities"].get<int>(), j["min_depth_m"].get<double>(),
              j["times_ms"]["total"].get<double>(), o.run.out_dir.c_str());
}

}  // namespace

void registerDepthCommand(CLI::App& app) {
  auto opts = std::make_shared<DepthOptions>();
  CLI::App* d = app.add_subcommand(
      "depth", "run the stereo pipeline on one frame of real fisheye images: cloud (PCD, PLY) and depth panorama");
  d->add_option("--rig", opts->run.rig, "calibration: a Kalibr camchain or an ITBT config")->required();
  d->add_option("images", opts->run.images, "one image per camera, in the calibration's order; - for a missing one")
      ->required();
  d->add_option("--out", opts->run.out_dir, "output folder: cloud.pcd, cloud.ply, depth_panorama.png, depth.json")
      ->required();
  d->add_option("--format", opts->format, "cloud file format")
      ->check(CLI::IsMember({"pcd", "ply", "both"}))
      ->capture_default_str();
  d->add_option("--min-range", opts->run.pipeline.confidence.min_range,
                "nearest range kept, metres from the body origin (the disparity range follows it)")
      ->capture_default_str();
  d->add_option("--max-range", opts->run.pipeline.confidence.max_range, "farthest range kept, metres")
      ->capture_default_str();
  d->add_option("--max-fov", opts->run.max_fov_deg, "full field of view of Kalibr cameras, degrees")
      ->capture_default_str();
  d->callback([opts] { runDepthCommand(*opts); });
}

}  // namespace omnitopo::cli
