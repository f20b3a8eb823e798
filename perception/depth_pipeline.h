#pragma once
// The omnidirectional depth pipeline: per frame, the fisheye images of a rig are checked, sampled into each
// pair's rectified views (remap tables built once), matched, filtered and triangulated, and the pairs' points
// fused into one body-frame cloud with each point's camera. A camera that is missing or unusable only blinds
// the pairs it belongs to; the frame says which sectors are blind (spec/perception.md STEREO-6).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/perception/clock.h"
#include "omnitopo/perception/disparity_depth.h"
#include "omnitopo/perception/rig.h"
#include "omnitopo/perception/stereo_matcher.h"
#include "omnitopo/perception/virtual_pair.h"

namespace omnitopo::perception {

/// When an image is unusable.
struct ImageQualityConfig {
  int dark_level = 8;               ///< grey level below which a pixel is dark
  double dark_fraction = 0.98;      ///< an image with more dark pixels than this is too dark
  int saturated_level = 250;        ///< grey level from which a pixel is saturated
  double saturated_fraction = 0.9;  ///< an image with more saturated pixels than this is saturated
  /// dark_level 0 to 255, saturated_level 1 to 255, fractions in (0, 1]; the error names the field.
  Status validate() const;
};

/// How the pipeline is built and run.
struct DepthPipelineConfig {
  VirtualViewConfig view;       ///< size and field of view of every virtual view
  ConfidenceConfig confidence;  ///< which matched pixels become points
  ImageQualityConfig quality;   ///< when an image is unusable
  /// Camera index pairs to match; empty: ringPairs(rig).
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  /// Stretch each view to the same mean and spread before matching (cameras differ in exposure).
  bool normalize_exposure = true;
  /// The most disparities the matcher searches (a multiple of 16): caps what disparityCount asks for.
  int max_disparities = 128;
  /// Checks view, confidence, quality and max_disparities; the error names the field ("view.width", ...). The
  /// pairs are checked by DepthPipeline::build.
  Status validate() const;
};

/// The disparity range a rig needs (STEREO-7): the smallest multiple of 16 above f b_max / min_depth (the
/// disparity of a point min_depth metres deep in front of the widest pair), at least 16, at most
/// max_disparities (a multiple of 16). Beyond the cap the nearest depth seen grows to f b_max / (count - 1).
int disparityCount(double f_b_max, double min_depth, int max_disparities);

/// What became of one camera's image.
enum class ImageState : std::uint8_t { Ok, Missing, WrongSize, WrongFormat, TooDark, Saturated };
/// "ok", "missing", ...
const char* imageStateName(ImageState s);

/// What became of one camera's image in a frame.
struct CameraReport {
  ImageState state = ImageState::Ok;  ///< Ok, or why the image was not used
  std::string message;                ///< empty when ok; otherwise what was wrong, for people
};

/// What one pair did in a frame.
struct PairReport {
  ///@{
  std::size_t left = 0, right = 0;  ///< camera indices of the pair (VirtualPair::left, right)
  ///@}
  bool ran = false;        ///< false: a camera of the pair was unusable
  PixelCounts counts;      ///< zero when it did not run
  std::size_t points = 0;  ///< points it added to the fused cloud
};

/// Body azimuth interval (degrees, counter-clockwise about the rig's up axis from the body x axis projected on
/// the horizontal plane): from_deg in [-180, 180), from_deg < to_deg <= from_deg + 360 (to_deg may pass 180).
struct AzimuthInterval {
  ///@{
  double from_deg = 0.0, to_deg = 0.0;  ///< the interval [from_deg, to_deg], degrees
  ///@}
};

/// Seconds per stage; all zero when no clock was given.
struct StageTimes {
  double prepare_s = 0.0;  ///< checks, grey conversion, pyramids
  double remap_s = 0.0;    ///< sampling the views from the fisheye images, exposure normalisation
  double match_s = 0.0;    ///< the matcher (twice per pair with two_way_check)
  double filter_s = 0.0;   ///< texture, confidence filter, triangulation
  double fuse_s = 0.0;     ///< joining the pairs' clouds, blind sectors
  /// Sum of the stages, seconds.
  double total() const { return prepare_s + remap_s + match_s + filter_s + fuse_s; }
};

/// One frame's depth.
struct DepthFrame {
  std::vector<Point3f> points_B;        ///< the fused cloud, body frame
  std::vector<std::uint8_t> camera_id;  ///< per point: the index of the left camera of its pair
  std::vector<CameraReport> cameras;    ///< per camera of the rig
  std::vector<PairReport> pairs;        ///< per pair
  std::vector<AzimuthInterval> blind;   ///< azimuths no running pair sees (1 degree resolution)
  std::vector<cv::Mat> ranges;          ///< per pair: range image of the left view (empty when not run)
  StageTimes times;                     ///< seconds per stage (zero without a clock)
  /// A camera was unusable.
  bool degraded() const;
};

/// The depth pipeline of one rig: built once (views and remap tables), then process() per frame.
class DepthPipeline {
 public:
  /// Builds every pair's views and tables. Error: the config is invalid, the rig is not (checkRig), or a pair
  /// cannot be built (the error names the pair).
  static Result<DepthPipeline> build(const Rig& rig, const DepthPipelineConfig& cfg);

  /// The rig it was built for.
  const Rig& rig() const noexcept { return rig_; }
  /// The configuration it was built with (pairs as given: empty when ringPairs chose them).
  const DepthPipelineConfig& config() const noexcept { return cfg_; }
  /// The virtual pairs, in the order of DepthFrame::pairs and DepthFrame::ranges.
  const std::vector<VirtualPair>& pairs() const noexcept { return pairs_; }
  /// Disparities the matcher searches: disparityCount(f b of the widest pair, confidence.min_range,
  /// max_disparities). The matched views are padded by this many columns, so every view column gets depth.
  int numDisparities() const noexcept { return num_disparities_; }
  /// The nearest depth (metres along a view's axis) the widest pair measures with numDisparities().
  double minDepth() const;
  /// Each pair's azimuth interval (its views' centre azimuth +- hfov / 2), degrees, in the order of pairs();
  /// from_deg wrapped into [-180, 180).
  std::vector<AzimuthInterval> pairSectors() const;

  /// One frame: images[i] is camera i's image (CV_8U grey or CV_8UC3 BGR; an empty Mat when it dropped out).
  /// Never fails: unusable images are reported and their pairs skipped. Precondition: images.size() equals
  /// the number of cameras.
  DepthFrame process(const std::vector<cv::Mat>& images, StereoMatcher& matcher, const Clock* clock = nullptr) const;

  /// The two rectified matched views of pair k (pair.pad columns more on the left, pad_right on the right) from
  /// the frame's grey images (exposure-normalised when configured); for tests and tools.
  std::pair<cv::Mat, cv::Mat> rectify(std::size_t k, const std::vector<cv::Mat>& grey_images) const;

 private:
  DepthPipeline() = default;
  /// A matched view and the gain its exposure normalisation applied (1 without).
  struct View {
    cv::Mat image;
    double gain = 1.0;
  };
  View view(const cv::Mat& source_level, const cv::Mat& map, const cv::Mat& valid) const;

  Rig rig_;
  DepthPipelineConfig cfg_;
  std::vector<VirtualPair> pairs_;
  Vec3 up_B_ = Vec3::UnitZ();
  int num_disparities_ = 16;
  double widest_fb_ = 0.0;
};

}  // namespace omnitopo::perception
