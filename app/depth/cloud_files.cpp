#include "omnitopo/app/depth/cloud_files.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "omnitopo/core/contract.h"

namespace omnitopo::depth {

namespace {
void append(std::string& out, const void* data, std::size_t n) { out.append(static_cast<const char*>(data), n); }

/// x y z as little-endian floats and the camera byte, per point (the host is little-endian: x86 and ARM).
std::string body(const std::vector<Point3f>& points, const std::vector<std::uint8_t>& camera) {
  std::string out;
  out.reserve(points.size() * 13);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float xyz[3] = {points[i].x(), points[i].y(), points[i].z()};
    append(out, xyz, sizeof xyz);
    out.push_back(static_cast<char>(camera[i]));
  }
  return out;
}
}  // namespace

std::string pcdBytes(const std::vector<Point3f>& points, const std::vector<std::uint8_t>& camera) {
  OMNITOPO_EXPECTS("STEREO-6", points.size() == camera.size());
  const std::string n = std::to_string(points.size());
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z camera\nSIZE 4 4 4 1\n"
         "TYPE F F F U\nCOUNT 1 1 1 1\nWIDTH " +
         n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA binary\n" + body(points, camera);
}

std::string plyBytes(const std::vector<Point3f>& points, const std::vector<std::uint8_t>& camera) {
  OMNITOPO_EXPECTS("STEREO-6", points.size() == camera.size());
  return "ply\nformat binary_little_endian 1.0\ncomment omnitopo depth: body frame, metres\nelement vertex " +
         std::to_string(points.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar camera\nend_header\n" +
         body(points, camera);
}

Status PanoramaConfig::validate() const {
  if (!(deg_per_px >= 0.05 && deg_per_px <= 10.0)) return Error{"must be 0.05 to 10 degrees", "deg_per_px"};
  if (!(el_min_deg >= -90.0 && el_min_deg < el_max_deg && el_max_deg <= 90.0))
    return Error{"must satisfy -90 <= el_min_deg < el_max_deg <= 90", "el_min_deg"};
  return Ok{};
}

cv::Mat rangePanorama(const std::vector<Point3f>& points_B, const PanoramaConfig& cfg) {
  OMNITOPO_EXPECTS("STEREO-6", cfg.validate().ok());
  const int cols = static_cast<int>(std::lround(360.0 / cfg.deg_per_px));
  const int rows = static_cast<int>(std::ceil((cfg.el_max_deg - cfg.el_min_deg) / cfg.deg_per_px));
  cv::Mat out(rows, cols, CV_32F, cv::Scalar(0.0f));
  constexpr double kDeg = 180.0 / std::numbers::pi;
  for (const Point3f& p : points_B) {
    const double r = p.cast<double>().norm();
    if (!(r > 0.0) || !std::isfinite(r)) continue;
    const double az = std::atan2(p.y(), p.x()) * kDeg;
    const double el = std::asin(std::clamp(p.z() / r, -1.0, 1.0)) * kDeg;
    if (el < cfg.el_min_deg || el >= cfg.el_max_deg) continue;
    const int u = std::clamp(static_cast<int>(std::floor((180.0 - az) / cfg.deg_per_px)), 0, cols - 1);
    const int v = std::clamp(static_cast<int>(std::floor((cfg.el_max_deg - el) / cfg.deg_per_px)), 0, rows - 1);
    float& cell = out.at<float>(v, u);
    if (cell == 0.0f || r < cell) cell = static_cast<float>(r);
  }
  return out;
}

cv::Mat colourPanorama(const cv::Mat& range, double max_range) {
  cv::Mat level(range.size(), CV_8U);
  for (int v = 0; v < range.rows; ++v)
    for (int u = 0; u < range.cols; ++u) {
      const double r = range.at<float>(v, u);
      level.at<std::uint8_t>(v, u) =
          static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(1.0 - r / max_range, 0.0, 1.0)));
    }
  cv::Mat colour;
  cv::applyColorMap(level, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(0, 0, 0), range == 0.0f);
  return colour;
}

cv::Mat millimetrePanorama(const cv::Mat& range) {
  cv::Mat mm;
  range.convertTo(mm, CV_16U, 1000.0);
  return mm;
}

Status writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{"cannot write the file", path};
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) return Error{"writing failed", path};
  return Ok{};
}

}  // namespace omnitopo::depth
