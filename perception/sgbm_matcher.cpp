#include "omnitopo/perception/sgbm_matcher.h"

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

Status SgbmConfig::validate() const {
  if (num_disparities < 16 || num_disparities > 512 || num_disparities % 16 != 0)
    return Error{"must be a multiple of 16 from 16 to 512", "num_disparities"};
  if (block_size < 3 || block_size > 11 || block_size % 2 == 0) return Error{"must be odd, 3 to 11", "block_size"};
  if (uniqueness_ratio < 0 || uniqueness_ratio > 100) return Error{"must be 0 to 100", "uniqueness_ratio"};
  if (disp12_max_diff > 64) return Error{"must be at most 64 (negative: off)", "disp12_max_diff"};
  if (speckle_window < 0) return Error{"must be >= 0", "speckle_window"};
  if (speckle_range < 0) return Error{"must be >= 0", "speckle_range"};
  if (pre_filter_cap < 1 || pre_filter_cap > 63) return Error{"must be 1 to 63", "pre_filter_cap"};
  return Ok{};
}

SgbmMatcher::SgbmMatcher(const SgbmConfig& cfg) : cfg_(cfg) {
  OMNITOPO_EXPECTS("STEREO-3", cfg.validate().ok());
  const int area = cfg.block_size * cfg.block_size;
  sgbm_ = cv::StereoSGBM::create(0, cfg.num_disparities, cfg.block_size, 8 * area, 32 * area, cfg.disp12_max_diff,
                                 cfg.pre_filter_cap, cfg.uniqueness_ratio, cfg.speckle_window, cfg.speckle_range,
                                 cfg.three_way ? cv::StereoSGBM::MODE_SGBM_3WAY : cv::StereoSGBM::MODE_SGBM);
}

MatcherInfo SgbmMatcher::info() const {
  return MatcherInfo{cfg_.three_way ? "opencv-sgbm-3way" : "opencv-sgbm", cfg_.num_disparities,
                     cfg_.disp12_max_diff >= 0};
}

cv::Mat SgbmMatcher::match(const cv::Mat& left, const cv::Mat& right) {
  OMNITOPO_EXPECTS("STEREO-3", left.type() == CV_8U && right.type() == CV_8U && left.size() == right.size());
  sgbm_->compute(left, right, raw_);
  // SGBM returns 16 x disparity in CV_16S, and (min disparity - 1) x 16 where it found none.
  cv::Mat out;
  raw_.convertTo(out, CV_32F, 1.0 / 16.0);
  return out;
}

}  // namespace omnitopo::perception
