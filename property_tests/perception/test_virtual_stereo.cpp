// Virtual stereo (spec/perception.md STEREO-*): rectification geometry and remap tables against the camera
// models, triangulation, the confidence filter's accounting, the pipeline's degraded modes; on the real data
// the rectification row error of matched features and the OmniNxt virtual pairs D2SLAM published.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "omnitopo/perception/depth_pipeline.h"
#include "omnitopo/perception/itbt_config.h"
#include "omnitopo/perception/kalibr_camchain.h"
#include "omnitopo/perception/scaled_model.h"
#include "omnitopo/perception/sgbm_matcher.h"
#include "property_tests/perception/data_files.h"
#include "property_tests/perception/model_generators.h"

using namespace omnitopo;
using namespace omnitopo::perception;
using namespace omnitopo::perception::testing;

namespace {
constexpr double kPi = std::numbers::pi;

/// A wide fisheye: Kannala-Brandt or MEI with at least 170 degrees.
CameraModelPtr genWideModel() { return *rc::gen::arbitrary<bool>() ? genKannalaBrandt(170.0) : genMei(1.0, 170.0); }

/// Two cameras b apart along body y, looking out at yaw +-45 degrees (+ noise) from the pair's direction +x.
Rig genPairRig() {
  Rig rig;
  const double b = *real(0.05, 0.4);
  for (int i = 0; i < 2; ++i) {
    Camera c;
    c.name = "cam" + std::to_string(i);
    c.model = genWideModel();
    const double yaw = (i == 0 ? 45.0 : -45.0) * kPi / 180.0 + *real(-0.1, 0.1);
    // Camera frame (x right, y down, z forward) looking along body yaw: z = (cos, sin, 0), y = -z_B.
    Eigen::Matrix3d R;
    R.col(2) = Vec3(std::cos(yaw), std::sin(yaw), *real(-0.05, 0.05)).normalized();
    R.col(1) = (Vec3(0, 0, -1) - R.col(2).z() * -1.0 * R.col(2)).normalized();
    R.col(1) = (R.col(1) - R.col(1).dot(R.col(2)) * R.col(2)).normalized();
    R.col(0) = R.col(1).cross(R.col(2));
    c.T_B_C.linear() = R;
    c.T_B_C.translation() = Vec3(*real(-0.02, 0.02), (i == 0 ? 0.5 : -0.5) * b, *real(-0.02, 0.02));
    rig.cameras.push_back(c);
  }
  rig.body_frame = "test";
  return rig;
}

/// Bilinear sample of a CV_32FC2 table at (u, v); nullopt if a corner has no source.
std::optional<Vec2> sampleTable(const cv::Mat& map, double u, double v) {
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  if (u0 < 0 || v0 < 0 || u0 + 1 >= map.cols || v0 + 1 >= map.rows) return std::nullopt;
  const double a = u - u0, b = v - v0;
  Vec2 out = Vec2::Zero();
  for (int dv = 0; dv < 2; ++dv)
    for (int du = 0; du < 2; ++du) {
      const cv::Vec2f s = map.at<cv::Vec2f>(v0 + dv, u0 + du);
      if (s[0] < 0.0f) return std::nullopt;
      out += (du ? a : 1 - a) * (dv ? b : 1 - b) * Vec2(s[0], s[1]);
    }
  return out;
}

cv::Mat readGrey(const std::string& rel) { return cv::imread(fisheyePath(rel), cv::IMREAD_GRAYSCALE); }

struct RowStats {
  std::size_t matches = 0;
  double median = 0.0, p90 = 0.0;
};

/// Where the 11 x 11 patch of a at pa lies in b within 4 px of pb, to a tenth of a pixel (normalised correlation,
/// parabola through the peak); nullopt when the best correlation is below 0.8 or the peak is on the border.
std::optional<cv::Point2d> refine(const cv::Mat& a, const cv::Mat& b, cv::Point2f pa, cv::Point2f pb) {
  const int r = 5, s = 4;
  const cv::Rect ta(cvRound(pa.x) - r, cvRound(pa.y) - r, 2 * r + 1, 2 * r + 1);
  const cv::Rect sb(cvRound(pb.x) - r - s, cvRound(pb.y) - r - s, 2 * (r + s) + 1, 2 * (r + s) + 1);
  const cv::Rect all(0, 0, a.cols, a.rows);
  if ((ta & all) != ta || (sb & all) != sb) return std::nullopt;
  cv::Mat score;
  cv::matchTemplate(b(sb), a(ta), score, cv::TM_CCOEFF_NORMED);
  double best = 0.0;
  cv::Point at;
  cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
  if (best < 0.8 || at.x == 0 || at.y == 0 || at.x == score.cols - 1 || at.y == score.rows - 1) return std::nullopt;
  auto peak = [](float m, float c, float p) { return 0.5 * double(m - p) / double(m - 2.0f * c + p); };
  const double dx = peak(score.at<float>(at.y, at.x - 1), score.at<float>(at.y, at.x), score.at<float>(at.y, at.x + 1));
  const double dy = peak(score.at<float>(at.y - 1, at.x), score.at<float>(at.y, at.x), score.at<float>(at.y + 1, at.x));
  // Patch centre in b, relative to pa's rounded position in a.
  return cv::Point2d(sb.x + at.x + r + dx - double(cvRound(pa.x)) + double(pa.x),
                     sb.y + at.y + r + dy - double(cvRound(pa.y)) + double(pa.y));
}

/// ORB features of two views matched (Lowe ratio 0.8, disparity in [-0.5, max_disp]) and refined to a tenth of a
/// pixel by correlation; the absolute row differences' median and 90th percentile. Rows differing by more than
/// 16 px are mismatches.
RowStats rowError(const cv::Mat& a, const cv::Mat& b, double max_disp) {
  cv::Ptr<cv::ORB> orb = cv::ORB::create(3000, 1.2f, 1, 15, 0, 2, cv::ORB::HARRIS_SCORE, 15, 5);
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db;
  orb->detectAndCompute(a, cv::noArray(), ka, da);
  orb->detectAndCompute(b, cv::noArray(), kb, db);
  RowStats s;
  if (da.empty() || db.empty()) return s;
  cv::BFMatcher bf(cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  bf.knnMatch(da, db, knn, 2);
  std::vector<double> dv;
  for (const auto& m : knn) {
    if (m.size() < 2 || m[0].distance > 0.8f * m[1].distance) continue;
    const cv::Point2f pa = ka[static_cast<std::size_t>(m[0].queryIdx)].pt;
    const cv::Point2f pb0 = kb[static_cast<std::size_t>(m[0].trainIdx)].pt;
    const std::optional<cv::Point2d> pb = refine(a, b, pa, pb0);
    if (!pb) continue;
    const double disp = pa.x - pb->x;
    if (disp < -0.5 || disp > max_disp) continue;
    if (std::abs(pa.y - pb->y) > 16.0) continue;
    dv.push_back(std::abs(pa.y - pb->y));
  }
  s.matches = dv.size();
  if (dv.empty()) return s;
  std::sort(dv.begin(), dv.end());
  s.median = dv[dv.size() / 2];
  s.p90 = dv[dv.size() * 9 / 10];
  return s;
}
}  // namespace

// spec: STEREO-1 STEREO-2
RC_GTEST_PROP(VirtualStereo, aPointLandsOnTheSameRowAndTheTablesAgreeWithTheModels, ()) {
  const Rig rig = genPairRig();
  VirtualViewConfig view;
  view.width = 96;
  view.height = 72;
  view.hfov_deg = *real(60.0, 110.0);
  const Result<VirtualPair> made = makeVirtualPair(rig, 0, 1, view);
  RC_ASSERT(made.ok());
  const VirtualPair& p = made.value();
  // The views look perpendicular to the baseline, to the side both cameras face.
  const Vec3 base_dir = (p.c_right_B - p.c_left_B).normalized();
  const Vec3 axes = rig.cameras[0].T_B_C.linear().col(2) + rig.cameras[1].T_B_C.linear().col(2);
  RC_ASSERT(std::abs(p.R_B_V.col(2).dot(base_dir)) < 1e-9);
  RC_ASSERT(p.R_B_V.col(2).dot(axes) > 0.0);
  // A point seen by the left view at (u, v) and depth z: the right view sees it on row v, disparity f b / z.
  const double u = *real(2.0, view.width - 3.0), v = *real(2.0, view.height - 3.0), z = *real(0.3, 8.0);
  const Vec3 p_B = p.c_left_B + p.R_B_V * (z * p.rayV(u, v));
  const Vec3 in_right = p.R_B_V.transpose() * (p_B - p.c_right_B);
  const double ur = p.cx + p.f * in_right.x() / in_right.z(), vr = p.cy + p.f * in_right.y() / in_right.z();
  RC_ASSERT(std::abs(vr - v) < 1e-9);
  RC_ASSERT(std::abs((u - ur) - p.f * p.baseline / z) < 1e-9);
  // Each table, interpolated, gives the fisheye pixel of the point (within the table's interpolation error).
  for (int side = 0; side < 2; ++side) {
    const Camera& cam = rig.cameras[side == 0 ? p.left : p.right];
    const std::optional<Vec2> want = cam.model->project(cam.T_B_C.inverse() * p_B);
    const std::optional<Vec2> got = side == 0 ? sampleTable(p.map_left, u, v) : sampleTable(p.map_right, ur, vr);
    if (!want || !got || !cam.model->inImage(*want)) continue;
    const int level = side == 0 ? p.level_left : p.level_right;
    const Vec2 at_level = (*want + Vec2(0.5, 0.5)) / double(1 << level) - Vec2(0.5, 0.5);
    RC_ASSERT((*got - at_level).norm() < 0.05);
  }
}

// spec: STEREO-4 STEREO-5
RC_GTEST_PROP(VirtualStereo, triangulationAndAccounting, ()) {
  const Rig rig = genPairRig();
  VirtualViewConfig view;
  view.width = 64;
  view.height = 48;
  const VirtualPair p = makeVirtualPair(rig, 0, 1, view).value();
  ConfidenceConfig cfg;
  cfg.min_range = *real(0.1, 1.0);
  cfg.max_range = cfg.min_range + *real(0.5, 6.0);
  cfg.point_step = *rc::gen::inRange(1, 4);
  cfg.min_texture = *real(0.0, 2.0);
  // A random disparity map (some holes), a random texture map, a right map equal to the left where consistent.
  cv::Mat disp(view.height, view.width, CV_32F), tex(view.height, view.width, CV_32F);
  std::vector<double> ds = *rc::gen::container<std::vector<double>>(16, real(-1.0, 40.0));
  std::vector<double> ts = *rc::gen::container<std::vector<double>>(16, real(0.0, 4.0));
  for (int v = 0; v < view.height; ++v)
    for (int u = 0; u < view.width; ++u) {
      disp.at<float>(v, u) = static_cast<float>(ds[static_cast<std::size_t>((u * 7 + v * 3) % 16)]);
      tex.at<float>(v, u) = static_cast<float>(ts[static_cast<std::size_t>((u * 5 + v) % 16)]);
    }
  const PairDepth out = depthFromDisparity(p, disp, nullptr, tex, cfg);
  std::size_t sampled = 0;
  for (int v = 0; v < view.height; v += cfg.point_step)
    for (int u = 0; u < view.width; u += cfg.point_step) ++sampled;
  RC_ASSERT(out.counts.total() == sampled);
  RC_ASSERT(out.counts.kept == out.points_B.size());
  // Every point is z = f b / d along its pixel's ray from the left centre, within the range bounds.
  std::size_t i = 0;
  for (int v = 0; v < view.height; v += cfg.point_step)
    for (int u = 0; u < view.width; u += cfg.point_step) {
      const float r = out.range.at<float>(v, u);
      if (r == 0.0f) continue;
      const double d = disp.at<float>(v, u);
      const Vec3 want = p.c_left_B + p.R_B_V * (p.f * p.baseline / d * p.rayV(u, v));
      RC_ASSERT(i < out.points_B.size());
      RC_ASSERT((out.points_B[i].cast<double>() - want).norm() < 1e-4 * (1.0 + want.norm()));
      // Kept by its range from the body origin; the range image holds the range from the left centre.
      const double from_body = out.points_B[i].cast<double>().norm();
      RC_ASSERT(from_body >= cfg.min_range * (1 - 1e-5) && from_body <= cfg.max_range * (1 + 1e-5));
      RC_ASSERT(std::abs(r - (want - p.c_left_B).norm()) < 1e-4 * (1.0 + r));
      RC_ASSERT(tex.at<float>(v, u) >= cfg.min_texture);
      ++i;
    }
  RC_ASSERT(i == out.points_B.size());
}

// spec: STEREO-5
TEST(VirtualStereo, leftRightCheckDropsInconsistentPixels) {
  Rig rig;
  for (int i = 0; i < 2; ++i) {
    Camera c;
    c.name = "c" + std::to_string(i);
    c.model = KannalaBrandtModel::make({200, 200, 320, 240, 0, 0, 0, 0, {640, 480}, 200}).value();
    c.T_B_C.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // looking along body x, level
    c.T_B_C.translation() = Vec3(0, i == 0 ? 0.1 : -0.1, 0);
    rig.cameras.push_back(c);
  }
  VirtualViewConfig view{64, 48, 90.0};
  const VirtualPair p = makeVirtualPair(rig, 0, 1, view).value();
  cv::Mat disp(48, 64, CV_32F, cv::Scalar(10.0f)), right(48, 64, CV_32F, cv::Scalar(10.0f)),
      tex(48, 64, CV_32F, cv::Scalar(9.0f));
  right.colRange(0, 20).setTo(cv::Scalar(14.0f));  // right pixels 0..19 disagree by 4 px
  ConfidenceConfig cfg;
  cfg.max_range = 100.0;
  const PairDepth out = depthFromDisparity(p, disp, &right, tex, cfg);
  // Left pixels u = 10..29 look at right pixels 0..19: those fail; u < 10 look outside the right view.
  EXPECT_EQ(out.counts.left_right, 20u * 48u);
  EXPECT_EQ(out.counts.outside_view, 10u * 48u);
  EXPECT_EQ(out.counts.kept, 34u * 48u);
}

// spec: STEREO-2 STEREO-4
RC_GTEST_PROP(VirtualStereo, paddedTablesAreTheViewExtendedAndTheFilterReadsTheirColumns, ()) {
  const Rig rig = genPairRig();
  VirtualViewConfig view;
  view.width = 64;
  view.height = 48;
  const VirtualPair plain = makeVirtualPair(rig, 0, 1, view).value();
  view.pad_left = *rc::gen::inRange(1, 40);
  view.pad_right = *rc::gen::inRange(0, 40);
  const VirtualPair padded = makeVirtualPair(rig, 0, 1, view).value();
  RC_ASSERT(padded.map_left.cols == 64 + view.pad_left + view.pad_right);
  RC_ASSERT(padded.f == plain.f && padded.cx == plain.cx);
  // The view's columns are the padded tables' columns pad .. pad + width - 1, exactly.
  const cv::Rect inner(view.pad_left, 0, 64, 48);
  RC_ASSERT(cv::norm(padded.map_left(inner), plain.map_left, cv::NORM_INF) == 0.0);
  RC_ASSERT(cv::norm(padded.map_right(inner), plain.map_right, cv::NORM_INF) == 0.0);
  // One disparity everywhere: the points of the padded pair are the plain pair's.
  const float d = static_cast<float>(*real(2.0, 20.0));
  ConfidenceConfig cfg;
  cfg.min_range = 0.01;
  cfg.max_range = 1e3;
  cfg.min_texture = 0.0;
  const cv::Mat tex_plain(48, 64, CV_32F, cv::Scalar(5.0f)),
      tex_padded(48, padded.map_left.cols, CV_32F, cv::Scalar(5.0f));
  const PairDepth a = depthFromDisparity(plain, cv::Mat(48, 64, CV_32F, cv::Scalar(d)), nullptr, tex_plain, cfg);
  const PairDepth b =
      depthFromDisparity(padded, cv::Mat(48, padded.map_left.cols, CV_32F, cv::Scalar(d)), nullptr, tex_padded, cfg);
  RC_ASSERT(b.range.cols == 64);
  // The padded right view has the columns the plain one lacked: at least as many kept, the shared ones equal.
  RC_ASSERT(b.counts.kept >= a.counts.kept);
  for (int v = 0; v < 48; ++v)
    for (int u = 0; u < 64; ++u)
      if (a.range.at<float>(v, u) > 0.0f) RC_ASSERT(a.range.at<float>(v, u) == b.range.at<float>(v, u));
}

// spec: STEREO-7
RC_GTEST_PROP(VirtualStereo, theDisparityCountIsTheSmallestThatReachesTheNearestDepth, ()) {
  const double fb = *real(0.0, 120.0), min_depth = *real(0.05, 3.0);
  const int cap = 16 * *rc::gen::inRange(1, 33);
  const int n = disparityCount(fb, min_depth, cap);
  RC_ASSERT(n % 16 == 0 && n >= 16 && n <= cap);
  const double need = fb / min_depth;  // the disparity of a point min_depth deep
  if (n < cap) RC_ASSERT(n - 1 >= need);
  if (n > 16) RC_ASSERT(n - 16 - 1 < need);  // 16 fewer would not reach it
}

// spec: STEREO-7 STEREO-2
TEST(VirtualStereo, theRigsDisparityRangeAndEveryColumnGetsDepth) {
  KalibrReadOptions o;
  o.max_fov_deg = 190.0;
  const Result<Rig> nxt = parseKalibrCamchain(readFisheyeText("omninxt/fisheye_cams.yaml"), "fisheye_cams.yaml", o);
  ASSERT_TRUE(nxt.ok());
  DepthPipelineConfig cfg;
  const DepthPipeline omninxt = DepthPipeline::build(nxt.value(), cfg).value();
  double widest = 0.0;
  for (const VirtualPair& p : omninxt.pairs()) widest = std::max(widest, p.baseline);
  std::printf("omninxt: widest pair %.4f m, f %.2f px: %d disparities\n", widest, cfg.view.focal(),
              omninxt.numDisparities());
  EXPECT_EQ(omninxt.numDisparities(), 80) << "its widest pair (0.154 m) needs 69.8 disparities for 0.3 m: 80";
  EXPECT_LE(omninxt.minDepth(), 0.3);
  const Result<Rig> itbt = parseItbtConfig(readFisheyeText("itbt_sample/config.yaml"), "config.yaml");
  const DepthPipeline pipe = DepthPipeline::build(itbt.value(), cfg).value();
  EXPECT_EQ(pipe.numDisparities(), 128) << "0.29 m pairs would need 144 for 0.3 m: capped";
  EXPECT_GT(pipe.minDepth(), 0.3);
  EXPECT_LT(pipe.minDepth(), 0.32);
  for (const VirtualPair& p : pipe.pairs()) EXPECT_EQ(p.pad, 128);
  // On the real frame the first 64 columns of every pair's view have depth (none had without the padding).
  SgbmConfig sc;
  sc.num_disparities = pipe.numDisparities();
  SgbmMatcher sgbm(sc);
  std::vector<cv::Mat> imgs;
  for (int c = 1; c <= 4; ++c) imgs.push_back(readGrey("itbt_sample/cam" + std::to_string(c) + "/00001.png"));
  const DepthFrame f = pipe.process(imgs, sgbm);
  int pairs_with_left_depth = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const int left = cv::countNonZero(f.ranges[k].colRange(0, 64));
    std::printf("itbt pair %zu: %d pixels with depth in view columns 0-63\n", k, left);
    pairs_with_left_depth += left > 64 * 240 / 20;
  }
  EXPECT_GE(pairs_with_left_depth, 3) << "frame 1's cam1-cam2 side is a plain wall";
}

// spec: STEREO-1
TEST(VirtualStereo, reproducesTheOmniNxtPairsD2slamPublished) {
  // D2SLAM splits each 190 degree fisheye into two 100 degree pinhole views turned -45 / +45 degrees about the
  // camera's y axis; pair (l, r) is l's +45 view and r's -45 view, recalibrated by Kalibr on the virtual images
  // (stereo_calib_*.yaml). Ours: one shared rotation for both views from the camchain.
  // D2SLAM calibrated the pairs against the camera-to-camera extrinsics (T_cn_cnm1), which differ from the
  // file's T_cam_imu by 1-2 cm: read the chain.
  KalibrReadOptions chain;
  chain.extrinsics = KalibrExtrinsics::CameraChain;
  const Result<Rig> rig = parseKalibrCamchain(readFisheyeText("omninxt/fisheye_cams.yaml"), "fisheye_cams.yaml", chain);
  ASSERT_TRUE(rig.ok());
  const char* files[4] = {"omninxt/stereo_calib_0_1_240_320.yaml", "omninxt/stereo_calib_1_2_240_320.yaml",
                          "omninxt/stereo_calib_2_3_240_320.yaml", "omninxt/stereo_calib_3_0_240_320.yaml"};
  const std::size_t left[4] = {0, 1, 2, 3}, right[4] = {1, 2, 3, 0};
  const VirtualViewConfig view{320, 240, 100.0};
  for (int k = 0; k < 4; ++k) {
    const Result<Rig> pub = parseKalibrCamchain(readFisheyeText(files[k]), files[k]);
    ASSERT_TRUE(pub.ok());
    const auto& K0 = dynamic_cast<const PinholeModel&>(*pub.value().cameras[0].model).params();
    const Eigen::Isometry3d T_l_r = pub.value().cameras[1].T_B_C;  // right view in the left view's frame
    const Result<VirtualPair> ours = makeVirtualPair(rig.value(), left[k], right[k], view);
    ASSERT_TRUE(ours.ok());
    const VirtualPair& p = ours.value();
    EXPECT_EQ(p.left, left[k]) << files[k];
    // Focal length within 1 %, principal point within 2.5 px, baseline within 6 mm.
    EXPECT_NEAR(p.f, K0.fx, 0.01 * K0.fx) << files[k];
    EXPECT_NEAR(p.f, K0.fy, 0.01 * K0.fy) << files[k];
    EXPECT_NEAR(p.cx, K0.cx, 2.5) << files[k];
    EXPECT_NEAR(p.cy, K0.cy, 2.5) << files[k];
    EXPECT_NEAR(p.baseline, T_l_r.translation().norm(), 0.006) << files[k];
    // D2SLAM's views from the camchain: their relative pose reproduces the published one (0.5 deg, 6 mm).
    const Camera& cl = rig.value().cameras[left[k]];
    const Camera& cr = rig.value().cameras[right[k]];
    const Eigen::Matrix3d R_B_Vl = cl.T_B_C.linear() * Eigen::AngleAxisd(kPi / 4, Vec3::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d R_B_Vr = cr.T_B_C.linear() * Eigen::AngleAxisd(-kPi / 4, Vec3::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d R_l_r = R_B_Vl.transpose() * R_B_Vr;
    const Vec3 t_l_r = R_B_Vl.transpose() * (cr.T_B_C.translation() - cl.T_B_C.translation());
    const double rot_err = Eigen::AngleAxisd(R_l_r.transpose() * T_l_r.linear()).angle() * 180.0 / kPi;
    const double t_err = (t_l_r - T_l_r.translation()).norm();
    // Our shared rotation is D2SLAM's left view turned by the few degrees its second calibration corrects.
    const double turn = Eigen::AngleAxisd(R_B_Vl.transpose() * p.R_B_V).angle() * 180.0 / kPi;
    std::printf(
        "%s: f %.2f (published %.2f), baseline %.4f m (published %.4f), D2SLAM views from the camchain vs "
        "published: rotation %.3f deg, translation %.4f m; our rectified frame vs D2SLAM's left view %.2f deg\n",
        files[k], p.f, K0.fx, p.baseline, T_l_r.translation().norm(), rot_err, t_err, turn);
    EXPECT_LT(rot_err, 0.5) << files[k];
    EXPECT_LT(t_err, 0.006) << files[k];
    EXPECT_LT(turn, 6.0) << files[k];
  }
}

// spec: STEREO-1
TEST(VirtualStereo, itbtRectificationRowErrorOfMatchedFeatures) {
  const Result<Rig> rig = parseItbtConfig(readFisheyeText("itbt_sample/config.yaml"), "config.yaml");
  ASSERT_TRUE(rig.ok());
  DepthPipelineConfig cfg;
  const Result<DepthPipeline> pipe = DepthPipeline::build(rig.value(), cfg);
  ASSERT_TRUE(pipe.ok()) << pipe.error().describe();
  ASSERT_EQ(pipe.value().pairs().size(), 4u);
  std::vector<double> medians;
  for (int frame = 1; frame <= 2; ++frame) {
    std::vector<cv::Mat> grey;
    for (int c = 1; c <= 4; ++c)
      grey.push_back(readGrey("itbt_sample/cam" + std::to_string(c) + "/0000" + std::to_string(frame) + ".png"));
    for (std::size_t k = 0; k < 4; ++k) {
      const auto [l, r] = pipe.value().rectify(k, grey);
      const VirtualPair& p = pipe.value().pairs()[k];
      const RowStats s = rowError(l, r, p.f * p.baseline / 0.3);
      std::printf("itbt frame %d pair %s-%s: %zu matches, row error median %.3f px, p90 %.3f px\n", frame,
                  rig.value().cameras[p.left].name.c_str(), rig.value().cameras[p.right].name.c_str(), s.matches,
                  s.median, s.p90);
      // Frame 2 faces a plain white wall on the cam1-cam2 side: too few features there to measure.
      if (s.matches < 25) continue;
      medians.push_back(s.median);
      EXPECT_LE(s.median, 1.0);
    }
  }
  EXPECT_GE(medians.size(), 6u) << "pair-frames with enough features to measure";
}

// spec: CAM-2
TEST(VirtualStereo, omninxtOneCameraTwoViewsAgree) {
  // One OmniNxt camera only: no stereo pair. Two pinhole views of it turned -25 / +25 degrees overlap by 50
  // degrees; a feature seen in both must map to one direction, i.e. view B's pixel turned into view A by the
  // rotation between them lands on A's pixel (zero baseline). This checks the MEI + radtan model on the real lens.
  const Result<Rig> rig = parseKalibrCamchain(readFisheyeText("omninxt/camera.yaml"), "camera.yaml");
  ASSERT_TRUE(rig.ok());
  const CameraModelPtr m = rig.value().cameras[0].model;
  const cv::Mat img = readGrey("omninxt/fisheye.png");
  ASSERT_FALSE(img.empty());
  const int W = 320, H = 240;
  const double f = W / 2.0 / std::tan(50.0 * kPi / 180.0);
  auto viewOf = [&](double yaw, Eigen::Matrix3d& R_C_V) {
    R_C_V = Eigen::AngleAxisd(yaw, Vec3::UnitY()).toRotationMatrix();
    cv::Mat map(H, W, CV_32FC2);
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const std::optional<Vec2> uv = m->project(R_C_V * Vec3((u - (W - 1) / 2.0) / f, (v - (H - 1) / 2.0) / f, 1));
        map.at<cv::Vec2f>(v, u) = uv ? cv::Vec2f(float(uv->x()), float(uv->y())) : cv::Vec2f(-1, -1);
      }
    cv::Mat out;
    cv::remap(img, out, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    return out;
  };
  Eigen::Matrix3d Ra, Rb;
  const cv::Mat a = viewOf(-25.0 * kPi / 180.0, Ra), b = viewOf(25.0 * kPi / 180.0, Rb);
  // Resample B into A's orientation, then matches must be at the same pixel.
  cv::Mat map(H, W, CV_32FC2);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const Vec3 d = Rb.transpose() * Ra * Vec3((u - (W - 1) / 2.0) / f, (v - (H - 1) / 2.0) / f, 1);
      map.at<cv::Vec2f>(v, u) =
          d.z() > 0.1 ? cv::Vec2f(float(f * d.x() / d.z() + (W - 1) / 2.0), float(f * d.y() / d.z() + (H - 1) / 2.0))
                      : cv::Vec2f(-1, -1);
    }
  cv::Mat b_in_a;
  cv::remap(b, b_in_a, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  const RowStats s = rowError(a, b_in_a, 1.0);
  std::printf("omninxt one camera, two views 50 deg apart: %zu matches, row error median %.3f px, p90 %.3f px\n",
              s.matches, s.median, s.p90);
  EXPECT_GT(s.matches, 30u);
  EXPECT_LE(s.median, 1.0);
}

/// Every pixel matched at one disparity, whatever the images: the pipeline's filter alone decides what is kept.
class ConstantMatcher final : public StereoMatcher {
 public:
  explicit ConstantMatcher(float d) : d_(d) {}
  MatcherInfo info() const override { return {"constant", 128, true}; }
  cv::Mat match(const cv::Mat& left, const cv::Mat&) override { return cv::Mat(left.size(), CV_32F, cv::Scalar(d_)); }

 private:
  float d_;
};

// spec: STEREO-5
RC_GTEST_PROP(DepthPipeline, textureIsJudgedInTheCamerasGreyLevelsNotTheNormalisedOnes, ()) {
  // Every kept pixel has, in the view as the camera saw it (no exposure normalisation), a texture of at least
  // min_texture (less the normalisation's rounding, half a grey level over its gain). Flat images with sensor
  // noise: normalisation stretches a flat view's noise to a textured view's spread (48 grey levels), and judged
  // after it, noise passed and was matched at random disparities (sky, bare walls: false returns 0.3-0.7 m away).
  static const Rig rig = [] {
    KalibrReadOptions o;
    o.max_fov_deg = 190.0;
    return scaledRig(parseKalibrCamchain(readFisheyeText("omninxt/fisheye_cams.yaml"), "omninxt", o).value(), 0.5)
        .value();
  }();
  static const DepthPipeline pipe = DepthPipeline::build(rig, DepthPipelineConfig{}).value();
  static const DepthPipeline raw_pipe = [] {
    DepthPipelineConfig c;
    c.normalize_exposure = false;
    return DepthPipeline::build(rig, c).value();
  }();
  const VirtualPair& p0 = pipe.pairs()[0];
  ConstantMatcher matcher(static_cast<float>(p0.f * p0.baseline / 1.5));  // 1.5 m in front of pair 0
  const double level = *rc::gen::inRange(60, 191);
  const double sigma = *real(0.5, 6.0);
  cv::RNG rng(*rc::gen::inRange<std::uint64_t>(1, 1u << 30));
  std::vector<cv::Mat> imgs;
  for (const Camera& c : rig.cameras) {
    cv::Mat noise(c.model->imageSize().height, c.model->imageSize().width, CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, level, sigma);
    cv::Mat img;
    noise.convertTo(img, CV_8U);
    imgs.push_back(img);
  }
  const DepthFrame f = pipe.process(imgs, matcher);
  const ConfidenceConfig& cc = pipe.config().confidence;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < pipe.pairs().size(); ++k) {
    const VirtualPair& p = pipe.pairs()[k];
    RC_ASSERT(f.pairs[k].ran);
    const cv::Mat raw = raw_pipe.rectify(k, imgs).first;
    cv::Scalar mean, sd;
    cv::meanStdDev(raw, mean, sd, p.valid_left);
    const double tolerance = sd[0] > 1.0 ? 0.5 * sd[0] / 48.0 + 1e-3 : 1e-3;
    const cv::Mat texture = textureMap(raw, cc.texture_block);
    for (int v = 0; v < p.height; ++v)
      for (int u = 0; u < p.width; ++u) {
        if (!(f.ranges[k].at<float>(v, u) > 0.0f)) continue;
        ++kept;
        RC_ASSERT(texture.at<float>(v, u + p.pad) >= cc.min_texture - tolerance);
      }
  }
  RC_CLASSIFY(kept == 0, "nothing kept");
  RC_CLASSIFY(kept > 0, "points kept");
}

// spec: STEREO-6
TEST(DepthPipeline, degradedInputsAreReportedNeverFatal) {
  const Result<Rig> rig = parseItbtConfig(readFisheyeText("itbt_sample/config.yaml"), "config.yaml");
  ASSERT_TRUE(rig.ok());
  DepthPipelineConfig cfg;
  const DepthPipeline pipe = DepthPipeline::build(rig.value(), cfg).value();
  // The pair sectors are AzimuthIntervals: from in [-180, 180), to = from + the views' width.
  for (const AzimuthInterval& a : pipe.pairSectors()) {
    EXPECT_GE(a.from_deg, -180.0);
    EXPECT_LT(a.from_deg, 180.0);
    EXPECT_NEAR(a.to_deg - a.from_deg, cfg.view.hfov_deg, 1e-9);
  }
  SgbmConfig sc;
  sc.num_disparities = pipe.numDisparities();
  SgbmMatcher sgbm(sc);
  std::vector<cv::Mat> imgs;
  for (int c = 1; c <= 4; ++c) imgs.push_back(readGrey("itbt_sample/cam" + std::to_string(c) + "/00001.png"));
  const DepthFrame all = pipe.process(imgs, sgbm);
  EXPECT_FALSE(all.degraded());
  EXPECT_TRUE(all.blind.empty());
  EXPECT_GT(all.points_B.size(), 10000u);
  for (const PairReport& r : all.pairs) EXPECT_TRUE(r.ran);

  // cam2 drops out, cam3 is black, then saturated, then the wrong size, then 16-bit.
  const cv::Mat bad[] = {cv::Mat(), cv::Mat::zeros(1532, 1600, CV_8U), cv::Mat(1532, 1600, CV_8U, cv::Scalar(255)),
                         cv::Mat::zeros(100, 100, CV_8U), cv::Mat(1532, 1600, CV_16U, cv::Scalar(1000))};
  const ImageState want[] = {ImageState::Missing, ImageState::TooDark, ImageState::Saturated, ImageState::WrongSize,
                             ImageState::WrongFormat};
  for (int i = 0; i < 5; ++i) {
    std::vector<cv::Mat> frame = imgs;
    frame[1] = bad[i];
    const DepthFrame out = pipe.process(frame, sgbm);
    EXPECT_TRUE(out.degraded());
    EXPECT_EQ(out.cameras[1].state, want[i]) << imageStateName(out.cameras[1].state) << ": " << out.cameras[1].message;
    EXPECT_FALSE(out.cameras[1].message.empty());
    std::size_t ran = 0;
    for (const PairReport& r : out.pairs) {
      ran += r.ran;
      EXPECT_EQ(r.ran, r.left != 1 && r.right != 1);
    }
    EXPECT_EQ(ran, 2u);
    for (std::uint8_t id : out.camera_id) EXPECT_NE(id, 1);
    // The two pairs with cam2 looked at the cam2 side: a blind arc there of 360 - 2 x 100 + the 10 degrees the
    // two remaining pairs overlap.
    ASSERT_EQ(out.blind.size(), 1u);
    EXPECT_NEAR(out.blind[0].to_deg - out.blind[0].from_deg, 170.0, 12.0);
    const double mid = (out.blind[0].from_deg + out.blind[0].to_deg) / 2.0;
    const Vec3 axis = rig.value().cameras[1].T_B_C.linear().col(2);
    EXPECT_NEAR(std::remainder(mid - std::atan2(axis.y(), axis.x()) * 180.0 / kPi, 360.0), 0.0, 15.0);
  }
  // Every camera gone: no points, the whole circle blind, no crash.
  const DepthFrame none = pipe.process(std::vector<cv::Mat>(4), sgbm);
  EXPECT_TRUE(none.points_B.empty());
  ASSERT_EQ(none.blind.size(), 1u);
  EXPECT_EQ(none.blind[0].to_deg - none.blind[0].from_deg, 360.0);
}

// spec: STEREO-3
TEST(SgbmMatcher, findsAKnownShiftAndSaysWhatItIs) {
  SgbmConfig cfg;
  EXPECT_TRUE(cfg.validate().ok());
  cfg.num_disparities = 40;
  EXPECT_EQ(cfg.validate().error().where, "num_disparities");
  cfg.num_disparities = 32;
  cfg.block_size = 4;
  EXPECT_EQ(cfg.validate().error().where, "block_size");
  cfg.block_size = 7;
  SgbmMatcher sgbm(cfg);
  EXPECT_EQ(sgbm.info().num_disparities, 32);
  EXPECT_TRUE(sgbm.info().checks_left_right);
  // A seeded random texture, and the right view the same texture moved 9 px to the left (disparity 9).
  cv::Mat wide(120, 200, CV_8U);
  cv::RNG rng(7);
  rng.fill(wide, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(wide, wide, cv::Size(3, 3), 0.8);
  const cv::Mat left = wide.colRange(0, 160).clone(), right = wide.colRange(9, 169).clone();
  const cv::Mat d = sgbm.match(left, right);
  ASSERT_EQ(d.type(), CV_32F);
  ASSERT_EQ(d.size(), left.size());
  std::size_t good = 0, n = 0;
  for (int v = 10; v < 110; ++v)
    for (int u = 50; u < 150; ++u, ++n) good += std::abs(d.at<float>(v, u) - 9.0f) < 0.5f;
  EXPECT_GT(good, n * 95 / 100);
  // A flat image has no texture: SGBM matches (almost) nothing there.
  const cv::Mat flat(120, 160, CV_8U, cv::Scalar(128));
  const cv::Mat none = sgbm.match(flat, flat);
  EXPECT_LT(cv::countNonZero(none.colRange(40, 160) > 0.0f), 120 * 120 / 20);
}
