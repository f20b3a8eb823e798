#pragma once
// Virtual stereo pairs: for two cameras whose fields of view overlap, two rectified pinhole views that share
// one rotation (x along the baseline, z towards the overlap), each centred on its own camera, and the remap
// tables that sample each fisheye image into its view, built once (spec/perception.md STEREO-1, STEREO-2).

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "omnitopo/core/result.h"
#include "omnitopo/perception/rig.h"

namespace omnitopo::perception {

/// The virtual views' pinhole: width x height pixels and the horizontal field of view.
struct VirtualViewConfig {
  int width = 320;          ///< pixels
  int height = 240;         ///< pixels
  double hfov_deg = 100.0;  ///< horizontal field of view of each view (D2SLAM: the 190 degree lens less 90)
  /// Columns the matched views extend to the left of the view (at least the matcher's disparity count): a
  /// matcher finds nothing in the first num_disparities columns of what it is given, so the tables sample
  /// that much more of each fisheye and every column of the view can get depth (STEREO-2).
  int pad_left = 0;
  /// Columns they extend to the right: the same for a right-to-left match (the two-way check), which finds
  /// nothing in the last num_disparities columns.
  int pad_right = 0;
  /// Names the bad field.
  Status validate() const;
  /// Focal length in pixels: (width / 2) / tan(hfov / 2).
  double focal() const;
};

/// One rectified pair: the geometry, and per view the table of source pixels.
struct VirtualPair {
  ///@{
  std::size_t left = 0, right = 0;  ///< camera indices in the rig; right sits at +x of left in the view frame
  ///@}
  Eigen::Matrix3d R_B_V = Eigen::Matrix3d::Identity();  ///< rotation of both views' frame in the body frame
  Vec3 c_left_B = Vec3::Zero();                         ///< left view's centre (the left camera's), body frame
  Vec3 c_right_B = Vec3::Zero();                        ///< right view's centre
  double baseline = 0.0;                                ///< |c_right - c_left|, metres
  ///@{
  double f = 0.0, cx = 0.0, cy = 0.0;  ///< pinhole of both views, pixels
  ///@}
  ///@{
  int width = 0, height = 0;  ///< size of both views, pixels
  ///@}
  int pad = 0;        ///< columns the matched views add on the left of the view (VirtualViewConfig::pad_left)
  int pad_right = 0;  ///< columns they add on the right (VirtualViewConfig::pad_right)
  ///@{
  int level_left = 0, level_right = 0;  ///< pyramid level of each fisheye image the tables sample
  ///@}
  ///@{
  /// CV_32FC2, (pad + width + pad_right) x height: source pixel (at that level) per matched-view pixel, -1 where
  /// none; matched-view column u + pad is view column u.
  cv::Mat map_left, map_right;
  ///@}
  ///@{
  cv::Mat valid_left, valid_right;  ///< CV_8U, the tables' size: 255 where the pixel has a source pixel
  ///@}

  /// Direction of view pixel (u, v) in the view frame (not unit).
  Vec3 rayV(double u, double v) const { return Vec3((u - cx) / f, (v - cy) / f, 1.0); }
  /// Bytes held by the tables.
  std::size_t memoryBytes() const;
};

/// Builds the pair of cameras a and b (either order; the builder puts the one at -x on the left so the views
/// are upright: their y axis agrees with the cameras' mean y axis). The views look along the mean of the two
/// optical axes made perpendicular to the baseline. A pyramid level is chosen per camera so that its angular
/// resolution at the view centre is at least the view's (at most level 4). Error when a == b, an index is out
/// of range, or the cameras coincide.
Result<VirtualPair> makeVirtualPair(const Rig& rig, std::size_t a, std::size_t b, const VirtualViewConfig& cfg);

/// The adjacent pairs of a ring of cameras: cameras sorted by the azimuth of their optical axes about the rig's
/// up axis (minus the mean camera y axis), each with the next; one pair for two cameras, none for one.
std::vector<std::pair<std::size_t, std::size_t>> ringPairs(const Rig& rig);

}  // namespace omnitopo::perception
