#pragma once
// From one pair's disparity to body-frame points, keeping only pixels that pass the confidence filter: a match,
// the left-right check, enough texture, and a range within bounds (spec/perception.md STEREO-4, STEREO-5).

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/perception/virtual_pair.h"

namespace omnitopo::perception {

/// The confidence filter.
struct ConfidenceConfig {
  /// Match right to left as well and compare, whatever the matcher; otherwise trust a matcher that checks
  /// itself (MatcherInfo::checks_left_right) and skip the check for one that does not.
  bool two_way_check = false;
  double lr_tolerance_px = 1.0;  ///< |d_left(u) - d_right(u - d)| allowed, pixels
  /// Mean |horizontal gradient| over the block, in the camera's grey levels per pixel (the pipeline undoes its
  /// exposure normalisation's gain before the test).
  double min_texture = 1.0;
  int texture_block = 7;  ///< odd block size of the texture measure, pixels
  /// Metres from the body origin, where the planner measures ranges from. The pipeline's matcher also searches
  /// enough disparities to reach this depth (DepthPipeline::numDisparities).
  double min_range = 0.3;
  double max_range = 5.0;  ///< metres from the body origin
  int point_step = 1;      ///< keep every step-th pixel along u and v (1: all)
  /// Names the bad field.
  Status validate() const;
};

/// Where every sampled pixel of a view went: each is counted exactly once (STEREO-5).
struct PixelCounts {
  std::size_t outside_view = 0;  ///< no source pixel in one of the two fisheye images
  std::size_t no_match = 0;      ///< the matcher found none
  std::size_t left_right = 0;    ///< failed the left-right check
  std::size_t low_texture = 0;   ///< too little texture to trust
  std::size_t out_of_range = 0;  ///< range from the body origin outside [min_range, max_range]
  std::size_t kept = 0;          ///< became a point
  /// Every sampled pixel: the sum of the six counts.
  std::size_t total() const { return outside_view + no_match + left_right + low_texture + out_of_range + kept; }
  /// Adds o's counts field by field (to sum pairs or frames).
  PixelCounts& operator+=(const PixelCounts& o);
};

/// One pair's depth.
struct PairDepth {
  std::vector<Point3f> points_B;  ///< body frame, metres
  /// CV_32F, width x height: metres from the left view's centre along each view pixel's ray; 0 where filtered out.
  cv::Mat range;
  PixelCounts counts;  ///< where every sampled pixel of the left view went
};

/// Mean absolute horizontal gradient of a CV_8U view over block x block windows (CV_32F).
cv::Mat textureMap(const cv::Mat& view, int block);

/// The points of one pair (STEREO-4): for a kept view pixel (u, v) with disparity d, z = f b / d and
/// p_B = c_left_B + R_B_V z ((u - cx) / f, (v - cy) / f, 1). The disparities and the texture are of the matched
/// views (pair.pad more columns on the left: view column u is their column u + pad). `disparity_right` (null: no
/// check here) is the right view's disparity for the two-way check; `texture` is textureMap of the left view.
PairDepth depthFromDisparity(const VirtualPair& pair, const cv::Mat& disparity_left, const cv::Mat* disparity_right,
                             const cv::Mat& texture, const ConfidenceConfig& cfg);

}  // namespace omnitopo::perception
