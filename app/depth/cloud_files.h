#pragma once
// A fused cloud as files: PCD (PCL's v0.7, binary) and PLY (binary little endian), each point with the index of
// the camera it came from; and an equirectangular panorama of the range from the body origin.

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"

namespace omnitopo::depth {

/// The bytes of a binary PCD file with fields x y z (float, metres) and camera (uint8).
std::string pcdBytes(const std::vector<Point3f>& points, const std::vector<std::uint8_t>& camera);
/// The bytes of a binary little-endian PLY file with vertex properties x y z (float) and camera (uchar).
std::string plyBytes(const std::vector<Point3f>& points, const std::vector<std::uint8_t>& camera);

/// The panorama's grid: azimuth over the full circle, elevation from el_min_deg to el_max_deg, deg_per_px each.
struct PanoramaConfig {
  double deg_per_px = 0.5;
  double el_min_deg = -60.0;
  double el_max_deg = 60.0;
  Status validate() const;
};

/// The nearest range from the body origin (metres) per cell, CV_32F, 0 where no point falls. Column u covers
/// azimuth 180 - (u + 0.5) deg_per_px (counter-clockwise from +x about +z: the panorama turns right from the
/// back), row v elevation el_max - (v + 0.5) deg_per_px. Points outside the band are left out.
cv::Mat rangePanorama(const std::vector<Point3f>& points_B, const PanoramaConfig& cfg);

/// The panorama coloured for people (near red, far blue, black where nothing), ranges up to max_range.
cv::Mat colourPanorama(const cv::Mat& range, double max_range);
/// The panorama in millimetres (CV_16U, 0 where nothing): for tools.
cv::Mat millimetrePanorama(const cv::Mat& range);

/// Writes bytes to path; the error names the path.
Status writeFile(const std::string& path, const std::string& bytes);

}  // namespace omnitopo::depth
