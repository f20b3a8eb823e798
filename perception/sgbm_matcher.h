#pragma once
// OpenCV's semi-global block matcher behind the StereoMatcher interface.

#include <opencv2/calib3d.hpp>

#include "omnitopo/core/result.h"
#include "omnitopo/perception/stereo_matcher.h"

namespace omnitopo::perception {

/// StereoSGBM settings; P1 and P2 default to 8 and 32 times the block area (OpenCV's recommendation).
struct SgbmConfig {
  int num_disparities = 64;   ///< a positive multiple of 16
  int block_size = 7;         ///< odd, 3 to 11
  int uniqueness_ratio = 10;  ///< percent margin of the best cost over the second best
  int disp12_max_diff = 1;    ///< left-right check inside SGBM, pixels; negative turns it off
  int speckle_window = 50;    ///< speckle filter: largest region counted as noise, pixels (0: off)
  int speckle_range = 2;      ///< disparity variation within a region, pixels
  int pre_filter_cap = 31;    ///< clip of the prefiltered x-derivative (OpenCV's preFilterCap), 1 to 63
  bool three_way = true;      ///< MODE_SGBM_3WAY (fast) instead of MODE_SGBM
  /// Names the bad field.
  Status validate() const;
};

/// OpenCV's StereoSGBM with minimum disparity 0; reuses its raw (CV_16S) disparity buffer between calls.
class SgbmMatcher final : public StereoMatcher {
 public:
  /// Precondition: cfg.validate() is ok.
  explicit SgbmMatcher(const SgbmConfig& cfg);
  /// "opencv-sgbm-3way" or "opencv-sgbm"; checks_left_right when disp12_max_diff >= 0.
  MatcherInfo info() const override;
  cv::Mat match(const cv::Mat& left, const cv::Mat& right) override;

 private:
  SgbmConfig cfg_;
  cv::Ptr<cv::StereoSGBM> sgbm_;
  cv::Mat raw_;
};

}  // namespace omnitopo::perception
