#pragma once
// One `omnitopo depth` run: a rig's calibration and one image per camera through the perception pipeline (SGBM),
// the fused cloud written as PCD and/or PLY, the depth panorama as PNG, and what happened as JSON.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "omnitopo/app/depth/cloud_files.h"
#include "omnitopo/core/result.h"
#include "omnitopo/perception/depth_pipeline.h"
#include "omnitopo/perception/sgbm_matcher.h"

namespace omnitopo::depth {

struct DepthRunOptions {
  std::string rig;                  ///< calibration file (Kalibr camchain or ITBT config)
  std::vector<std::string> images;  ///< one per camera, in the calibration's order; "-" for a camera that dropped out
  std::string out_dir;
  bool pcd = true, ply = true;
  double max_fov_deg = 190.0;  ///< Kalibr cameras' full field of view
  perception::DepthPipelineConfig pipeline;
  perception::SgbmConfig sgbm;  ///< num_disparities is the pipeline's (STEREO-7)
  PanoramaConfig panorama;
  int opencv_threads = 1;  ///< fixed, so that the cloud is the same on every machine (SGBM splits by threads)
};

/// Runs it and writes cloud.pcd, cloud.ply, depth_panorama.png (colour), depth_panorama_mm.png (16-bit mm) and
/// depth.json into out_dir; returns the JSON. An image that is not there, a wrong number of images, a broken
/// calibration or an unwritable folder is an Error naming it; an image that does not decode, has the wrong size
/// or format, or is black or saturated is reported in the JSON and its pairs are skipped (degraded, not fatal).
Result<nlohmann::json> runDepth(const DepthRunOptions& options);

}  // namespace omnitopo::depth
