#pragma once
// The stereo matcher interface: rectified 8-bit views in, the left view's disparity out. OpenCV's StereoSGBM is
// the CPU matcher (sgbm_matcher.h); a learned matcher plugs in behind the same interface.

#include <string>

#include <opencv2/core.hpp>

namespace omnitopo::perception {

/// What a matcher is, as data.
struct MatcherInfo {
  std::string name;                ///< "opencv-sgbm", ...
  int num_disparities = 0;         ///< disparities searched: 0 .. num_disparities - 1 pixels
  bool checks_left_right = false;  ///< its output already drops pixels that fail a left-right check
};

/// A stereo matcher for rectified pairs; match() is not const so a matcher may keep buffers or a model.
class StereoMatcher {
 public:
  virtual ~StereoMatcher() = default;
  /// What it is: name, disparity range, whether it checks left-right itself.
  virtual MatcherInfo info() const = 0;
  /// Disparity of every left pixel (CV_32F, pixels, d >= 0; negative where there is no match) for rectified
  /// views of the same size and type CV_8U. The right view's pixel of left pixel (u, v) is (u - d, v).
  virtual cv::Mat match(const cv::Mat& left, const cv::Mat& right) = 0;
};

}  // namespace omnitopo::perception
