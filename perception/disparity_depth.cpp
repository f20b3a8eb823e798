#include "omnitopo/perception/disparity_depth.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

Status ConfidenceConfig::validate() const {
  if (!(lr_tolerance_px >= 0.0 && lr_tolerance_px <= 64.0)) return Error{"must be 0 to 64 pixels", "lr_tolerance_px"};
  if (!(min_texture >= 0.0) || !std::isfinite(min_texture)) return Error{"must be >= 0", "min_texture"};
  if (texture_block < 1 || texture_block > 31 || texture_block % 2 == 0)
    return Error{"must be odd, 1 to 31", "texture_block"};
  if (!(min_range > 0.0) || !std::isfinite(min_range)) return Error{"must be positive metres", "min_range"};
  if (!(max_range > min_range) || !std::isfinite(max_range))
    return Error{"must be finite and above min_range", "max_range"};
  if (point_step < 1 || point_step > 64) return Error{"must be 1 to 64", "point_step"};
  return Ok{};
}

PixelCounts& PixelCounts::operator+=(const PixelCounts& o) {
  outside_view += o.outside_view;
  no_match += o.no_match;
  left_right += o.left_right;
  low_texture += o.low_texture;
  out_of_range += o.out_of_range;
  kept += o.kept;
  return *this;
}

cv::Mat textureMap(const cv::Mat& view, int block) {
  cv::Mat gx, mag, out;
  cv::Sobel(view, gx, CV_16S, 1, 0, 1);  // [-1 0 1]: twice the central difference
  gx = cv::abs(gx);
  gx.convertTo(mag, CV_32F, 0.5);
  cv::blur(mag, out, cv::Size(block, block), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  return out;
}

PairDepth depthFromDisparity(const VirtualPair& pair, const cv::Mat& disparity_left, const cv::Mat* disparity_right,
                             const cv::Mat& texture, const ConfidenceConfig& cfg) {
  OMNITOPO_EXPECTS("STEREO-4", cfg.validate().ok() && disparity_left.type() == CV_32F &&
                                   disparity_left.rows == pair.height &&
                                   disparity_left.cols == pair.pad + pair.width + pair.pad_right &&
                                   texture.type() == CV_32F && texture.size() == disparity_left.size() &&
                                   (!disparity_right || disparity_right->size() == disparity_left.size()));
  PairDepth out;
  out.range = cv::Mat::zeros(pair.height, pair.width, CV_32F);
  const double fb = pair.f * pair.baseline;
  const Eigen::Matrix3f R = pair.R_B_V.cast<float>();
  const Point3f c = pair.c_left_B.cast<float>();
  std::size_t sampled = 0;
  for (int v = 0; v < pair.height; v += cfg.point_step) {
    // Rows of the matched views, from view column 0.
    const float* d_row = disparity_left.ptr<float>(v) + pair.pad;
    const float* t_row = texture.ptr<float>(v) + pair.pad;
    const std::uint8_t* ok_l = pair.valid_left.ptr<std::uint8_t>(v) + pair.pad;
    const std::uint8_t* ok_r = pair.valid_right.ptr<std::uint8_t>(v);
    float* range_row = out.range.ptr<float>(v);
    for (int u = 0; u < pair.width; u += cfg.point_step) {
      ++sampled;
      const float d = d_row[u];
      // The right view's matched column (from its column 0) of this pixel.
      const int ur = pair.pad + (d > 0.0f ? static_cast<int>(std::lround(static_cast<double>(u) - d)) : u);
      if (!ok_l[u] || ur < 0 || !ok_r[ur]) {
        ++out.counts.outside_view;
        continue;
      }
      if (!(d > 0.0f)) {
        ++out.counts.no_match;
        continue;
      }
      if (disparity_right) {
        const float dr = disparity_right->ptr<float>(v)[ur];
        if (!(dr > 0.0f) || std::abs(dr - d) > cfg.lr_tolerance_px) {
          ++out.counts.left_right;
          continue;
        }
      }
      if (t_row[u] < cfg.min_texture) {
        ++out.counts.low_texture;
        continue;
      }
      const double z = fb / d;
      const Vec3 p_V = z * pair.rayV(u, v);
      const Point3f p_B = c + R * p_V.cast<float>();
      const double range_B = p_B.cast<double>().norm();
      if (range_B < cfg.min_range || range_B > cfg.max_range) {
        ++out.counts.out_of_range;
        continue;
      }
      ++out.counts.kept;
      range_row[u] = static_cast<float>(p_V.norm());
      out.points_B.push_back(p_B);
    }
  }
  OMNITOPO_ENSURES("STEREO-5", out.counts.total() == sampled && out.counts.kept == out.points_B.size());
  for (const Point3f& p : out.points_B)
    OMNITOPO_ENSURES("STEREO-4", p.norm() <= cfg.max_range * (1 + 1e-5) && p.norm() >= cfg.min_range * (1 - 1e-5));
  return out;
}

}  // namespace omnitopo::perception
