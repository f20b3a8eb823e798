#include "omnitopo/perception/depth_pipeline.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

namespace {
constexpr double kPi = std::numbers::pi;

double now(const Clock* clock) { return clock ? clock->seconds() : 0.0; }

/// Checks one image and makes it grey; the report says what was wrong.
CameraReport checkImage(const cv::Mat& img, const Camera& cam, const ImageQualityConfig& q, cv::Mat& grey) {
  const ImageSize want = cam.model->imageSize();
  auto fail = [](ImageState s, std::string m) { return CameraReport{s, std::move(m)}; };
  if (img.empty()) return fail(ImageState::Missing, "no image");
  if (img.depth() != CV_8U || (img.channels() != 1 && img.channels() != 3))
    return fail(ImageState::WrongFormat, "expected 8-bit grey or colour, got depth " + std::to_string(img.depth()) +
                                             " with " + std::to_string(img.channels()) + " channels");
  if (img.cols != want.width || img.rows != want.height)
    return fail(ImageState::WrongSize, "expected " + std::to_string(want.width) + " x " + std::to_string(want.height) +
                                           ", got " + std::to_string(img.cols) + " x " + std::to_string(img.rows));
  if (img.channels() == 3)
    cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  else
    grey = img;
  std::size_t n = 0, dark = 0, bright = 0;
  for (int v = 0; v < grey.rows; v += 4) {
    const std::uint8_t* row = grey.ptr<std::uint8_t>(v);
    for (int u = 0; u < grey.cols; u += 4, ++n) {
      dark += row[u] < q.dark_level;
      bright += row[u] >= q.saturated_level;
    }
  }
  if (static_cast<double>(dark) > q.dark_fraction * static_cast<double>(n))
    return fail(ImageState::TooDark, std::to_string(100 * dark / n) + " % of the pixels are dark");
  if (static_cast<double>(bright) > q.saturated_fraction * static_cast<double>(n))
    return fail(ImageState::Saturated, std::to_string(100 * bright / n) + " % of the pixels are saturated");
  return {};
}

double azimuthDeg(const Vec3& d, const Vec3& up) {
  const Vec3 x_h = (Vec3::UnitX() - Vec3::UnitX().dot(up) * up);
  const Vec3 ref =
      x_h.norm() > 1e-6 ? Vec3(x_h.normalized()) : Vec3((Vec3::UnitY() - Vec3::UnitY().dot(up) * up).normalized());
  const Vec3 ref90 = up.cross(ref);
  return std::atan2(d.dot(ref90), d.dot(ref)) * 180.0 / kPi;
}
}  // namespace

Status ImageQualityConfig::validate() const {
  if (dark_level < 0 || dark_level > 255) return Error{"must be 0 to 255", "dark_level"};
  if (saturated_level < 1 || saturated_level > 255) return Error{"must be 1 to 255", "saturated_level"};
  if (!(dark_fraction > 0.0 && dark_fraction <= 1.0)) return Error{"must be in (0, 1]", "dark_fraction"};
  if (!(saturated_fraction > 0.0 && saturated_fraction <= 1.0)) return Error{"must be in (0, 1]", "saturated_fraction"};
  return Ok{};
}

Status DepthPipelineConfig::validate() const {
  if (Status s = view.validate(); !s) return Error{s.error().message, "view." + s.error().where};
  if (Status s = confidence.validate(); !s) return Error{s.error().message, "confidence." + s.error().where};
  if (Status s = quality.validate(); !s) return Error{s.error().message, "quality." + s.error().where};
  if (max_disparities < 16 || max_disparities > 512 || max_disparities % 16 != 0)
    return Error{"must be a multiple of 16 from 16 to 512", "max_disparities"};
  if (view.pad_left != 0 || view.pad_right != 0)
    return Error{"set by the pipeline from the disparity count, leave 0", "view.pad_left"};
  return Ok{};
}

int disparityCount(double f_b_max, double min_depth, int max_disparities) {
  OMNITOPO_EXPECTS("STEREO-7", f_b_max >= 0.0 && std::isfinite(f_b_max) && min_depth > 0.0 && max_disparities >= 16 &&
                                   max_disparities % 16 == 0);
  // Disparities 0 .. count - 1 are searched: count - 1 must reach f b / min_depth.
  const double need = std::min(f_b_max / min_depth + 1.0, 4096.0);
  const int count = std::clamp(static_cast<int>(std::ceil(need / 16.0)) * 16, 16, max_disparities);
  OMNITOPO_ENSURES("STEREO-7", count % 16 == 0 && count >= 16 && count <= max_disparities &&
                                   (count == max_disparities || count - 1 >= f_b_max / min_depth - 1e-9));
  return count;
}

const char* imageStateName(ImageState s) {
  switch (s) {
    case ImageState::Ok: return "ok";
    case ImageState::Missing: return "missing";
    case ImageState::WrongSize: return "wrong size";
    case ImageState::WrongFormat: return "wrong format";
    case ImageState::TooDark: return "too dark";
    case ImageState::Saturated: return "saturated";
  }
  return "?";
}

bool DepthFrame::degraded() const {
  return std::any_of(cameras.begin(), cameras.end(), [](const CameraReport& c) { return c.state != ImageState::Ok; });
}

Result<DepthPipeline> DepthPipeline::build(const Rig& rig, const DepthPipelineConfig& cfg) {
  if (Status s = cfg.validate(); !s) return s.error();
  if (Status s = checkRig(rig); !s) return s.error();
  if (rig.cameras.size() > 255) return Error{"at most 255 cameras", "cameras"};
  DepthPipeline p;
  p.rig_ = rig;
  p.cfg_ = cfg;
  const auto pairs = cfg.pairs.empty() ? ringPairs(rig) : cfg.pairs;
  if (pairs.empty()) return Error{"the rig has no pair of cameras to match", "pairs"};
  for (const auto& [a, b] : pairs) {
    if (a >= rig.cameras.size() || b >= rig.cameras.size()) continue;  // makeVirtualPair names it below
    const double baseline = (rig.cameras[a].T_B_C.translation() - rig.cameras[b].T_B_C.translation()).norm();
    p.widest_fb_ = std::max(p.widest_fb_, cfg.view.focal() * baseline);
  }
  p.num_disparities_ = disparityCount(p.widest_fb_, cfg.confidence.min_range, cfg.max_disparities);
  VirtualViewConfig view = cfg.view;
  view.pad_left = p.num_disparities_;
  view.pad_right = cfg.confidence.two_way_check ? p.num_disparities_ : 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    Result<VirtualPair> vp = makeVirtualPair(rig, pairs[k].first, pairs[k].second, view);
    if (!vp) return Error{vp.error().message, "pairs[" + std::to_string(k) + "]"};
    p.pairs_.push_back(std::move(vp.value()));
  }
  Vec3 down = Vec3::Zero();
  for (const Camera& c : rig.cameras) down += c.T_B_C.linear().col(1);
  p.up_B_ = down.norm() > 1e-9 ? Vec3(-down.normalized()) : Vec3(Vec3::UnitZ());
  return p;
}

double DepthPipeline::minDepth() const { return widest_fb_ / (num_disparities_ - 1); }

std::vector<AzimuthInterval> DepthPipeline::pairSectors() const {
  std::vector<AzimuthInterval> out;
  for (const VirtualPair& p : pairs_) {
    const double c = azimuthDeg(p.R_B_V.col(2), up_B_);
    double from = c - cfg_.view.hfov_deg / 2.0;
    from -= 360.0 * std::floor((from + 180.0) / 360.0);
    out.push_back({from, from + cfg_.view.hfov_deg});
  }
  return out;
}

DepthPipeline::View DepthPipeline::view(const cv::Mat& source_level, const cv::Mat& map, const cv::Mat& valid) const {
  View out;
  cv::remap(source_level, out.image, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  if (cfg_.normalize_exposure) {
    cv::Scalar mean, sd;
    cv::meanStdDev(out.image, mean, sd, valid);
    if (sd[0] > 1.0) {
      out.gain = 48.0 / sd[0];
      out.image.convertTo(out.image, CV_8U, out.gain, 128.0 - out.gain * mean[0]);
    }
  }
  return out;
}

std::pair<cv::Mat, cv::Mat> DepthPipeline::rectify(std::size_t k, const std::vector<cv::Mat>& grey) const {
  OMNITOPO_EXPECTS("STEREO-6", k < pairs_.size() && grey.size() == rig_.cameras.size());
  const VirtualPair& p = pairs_[k];
  auto level = [](const cv::Mat& img, int l) {
    cv::Mat out = img;
    for (int i = 0; i < l; ++i) cv::pyrDown(out, out);
    return out;
  };
  return {view(level(grey[p.left], p.level_left), p.map_left, p.valid_left).image,
          view(level(grey[p.right], p.level_right), p.map_right, p.valid_right).image};
}

DepthFrame DepthPipeline::process(const std::vector<cv::Mat>& images, StereoMatcher& matcher,
                                  const Clock* clock) const {
  OMNITOPO_EXPECTS("STEREO-6", images.size() == rig_.cameras.size());
  DepthFrame frame;
  double t = now(clock);
  auto lap = [&](double& into) {
    const double t2 = now(clock);
    into += t2 - t;
    t = t2;
  };
  // Check each image and build the pyramid levels its pairs sample.
  const std::size_t n = rig_.cameras.size();
  std::vector<std::vector<cv::Mat>> levels(n);
  std::vector<int> max_level(n, 0);
  for (const VirtualPair& p : pairs_) {
    max_level[p.left] = std::max(max_level[p.left], p.level_left);
    max_level[p.right] = std::max(max_level[p.right], p.level_right);
  }
  for (std::size_t i = 0; i < n; ++i) {
    cv::Mat grey;
    frame.cameras.push_back(checkImage(images[i], rig_.cameras[i], cfg_.quality, grey));
    if (frame.cameras.back().state != ImageState::Ok) continue;
    levels[i].push_back(grey);
    for (int l = 1; l <= max_level[i]; ++l) {
      cv::Mat down;
      cv::pyrDown(levels[i].back(), down);
      levels[i].push_back(down);
    }
  }
  lap(frame.times.prepare_s);
  const bool two_way = cfg_.confidence.two_way_check;
  std::vector<PairDepth> depths(pairs_.size());
  frame.ranges.resize(pairs_.size());
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const VirtualPair& p = pairs_[k];
    PairReport report;
    report.left = p.left;
    report.right = p.right;
    report.ran = frame.cameras[p.left].state == ImageState::Ok && frame.cameras[p.right].state == ImageState::Ok;
    if (report.ran) {
      const View left_view = view(levels[p.left][static_cast<std::size_t>(p.level_left)], p.map_left, p.valid_left);
      const cv::Mat& left = left_view.image;
      const cv::Mat right =
          view(levels[p.right][static_cast<std::size_t>(p.level_right)], p.map_right, p.valid_right).image;
      lap(frame.times.remap_s);
      const cv::Mat disp = matcher.match(left, right);
      OMNITOPO_ENSURES("STEREO-3", disp.type() == CV_32F && disp.size() == left.size());
      cv::Mat disp_right;
      if (two_way) {
        cv::Mat lf, rf, dr;
        cv::flip(left, lf, 1);
        cv::flip(right, rf, 1);
        dr = matcher.match(rf, lf);
        cv::flip(dr, disp_right, 1);
      }
      lap(frame.times.match_s);
      // Texture is judged in the camera's own grey levels: the normalisation's gain stretches a low-contrast
      // view's sensor noise along with its content (a view of sky or a bare wall: gain 5-20), and noise that
      // passes min_texture is matched at random disparities, mostly large ones (false returns 0.3-0.7 m away).
      cv::Mat texture = textureMap(left, cfg_.confidence.texture_block);
      if (left_view.gain != 1.0) texture *= 1.0 / left_view.gain;
      depths[k] = depthFromDisparity(p, disp, two_way ? &disp_right : nullptr, texture, cfg_.confidence);
      report.counts = depths[k].counts;
      report.points = depths[k].points_B.size();
      frame.ranges[k] = depths[k].range;
      lap(frame.times.filter_s);
    }
    frame.pairs.push_back(report);
  }
  std::size_t total = 0;
  for (const PairDepth& d : depths) total += d.points_B.size();
  frame.points_B.reserve(total);
  frame.camera_id.reserve(total);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    frame.points_B.insert(frame.points_B.end(), depths[k].points_B.begin(), depths[k].points_B.end());
    frame.camera_id.insert(frame.camera_id.end(), depths[k].points_B.size(), static_cast<std::uint8_t>(pairs_[k].left));
  }
  // Blind sectors: the 1-degree azimuth bins no running pair's views cover.
  const std::vector<AzimuthInterval> sectors = pairSectors();
  bool seen[360] = {};
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (!frame.pairs[k].ran) continue;
    for (int b = 0; b < 360; ++b) {
      const double centre = -180.0 + b + 0.5;
      const double off = std::remainder(centre - (sectors[k].from_deg + sectors[k].to_deg) / 2.0, 360.0);
      if (std::abs(off) <= cfg_.view.hfov_deg / 2.0) seen[b] = true;
    }
  }
  for (int b = 0; b < 360;) {
    if (seen[b]) {
      ++b;
      continue;
    }
    int e = b;
    while (e < 360 && !seen[e]) ++e;
    frame.blind.push_back({-180.0 + b, -180.0 + e});
    b = e;
  }
  // An arc through 180 degrees is one interval.
  if (frame.blind.size() > 1 && frame.blind.front().from_deg == -180.0 && frame.blind.back().to_deg == 180.0) {
    frame.blind.back().to_deg = frame.blind.front().to_deg + 360.0;
    frame.blind.erase(frame.blind.begin());
  }
  lap(frame.times.fuse_s);
  OMNITOPO_ENSURES("STEREO-6", frame.points_B.size() == frame.camera_id.size() && frame.cameras.size() == n &&
                                   frame.pairs.size() == pairs_.size());
  return frame;
}

}  // namespace omnitopo::perception
