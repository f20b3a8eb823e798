// Tests of sim/camera_renderer.h (spec/render.md RENDER-*): every pixel's range is the ground truth's ray cast,
// grey levels are seeded and exposed per camera, surfaces are textured but for the bare patches; and the rendered
// OmniNxt rig gives the stereo pipeline depth that agrees with the rendered ranges.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/perception/depth_pipeline.h"
#include "omnitopo/perception/kalibr_camchain.h"
#include "omnitopo/perception/kannala_brandt_model.h"
#include "omnitopo/perception/mei_model.h"
#include "omnitopo/perception/pinhole_model.h"
#include "omnitopo/perception/scaled_model.h"
#include "omnitopo/perception/sgbm_matcher.h"
#include "omnitopo/sim/camera_renderer.h"
#include "property_tests/sim/test_util.h"

namespace omnitopo::sim {
namespace {

constexpr double kPi = std::numbers::pi;

double real(double lo, double hi) { return lo + (hi - lo) * *rc::gen::inRange(0, 10001) / 10000.0; }

/// A small wide camera (Kannala-Brandt or MEI, 80 x 60, 150-220 degrees) at a random pose near the body.
perception::Camera genCamera(const std::string& name) {
  perception::Camera c;
  c.name = name;
  if (*rc::gen::arbitrary<bool>()) {
    perception::KannalaBrandtParams p{
        real(15, 30), real(15, 30), real(38, 42), real(28, 32), real(-0.05, 0.05), 0, 0, 0, {80, 60}, real(150, 220)};
    c.model = perception::KannalaBrandtModel::make(p).value();
  } else {
    perception::MeiParams p;
    p.xi = real(1.0, 2.5);
    p.fx = p.fy = real(40, 80);
    p.cx = 40;
    p.cy = 30;
    p.size = {80, 60};
    p.max_fov_deg = real(150, 200);
    c.model = perception::MeiModel::make(p).value();
  }
  c.T_B_C.linear() = (Eigen::AngleAxisd(real(-kPi, kPi), Vec3::UnitZ()) *
                      Eigen::AngleAxisd(real(-0.3, 0.3), Vec3::UnitX()) * Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()))
                         .toRotationMatrix();
  c.T_B_C.translation() = Vec3(real(-0.1, 0.1), real(-0.1, 0.1), real(-0.05, 0.05));
  return c;
}

Eigen::Isometry3d genPose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(real(0.5, 5.5), real(0.5, 3.5), real(0.4, 2.6));
  T.linear() = Eigen::AngleAxisd(real(-kPi, kPi), Vec3::UnitZ()).toRotationMatrix();
  return T;
}

std::string readData(const std::string& rel) {
  std::ifstream in(std::string(OMNITOPO_DATA_DIR) + "/" + rel, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// The OmniNxt rig as the simulator flies it: the camchain's IMU frame (z up), the 190 degree field of view of
/// its depth settings, rendered at `scale` of the 1280 x 720 calibration.
perception::Rig omninxt(double scale) {
  perception::KalibrReadOptions o;
  o.max_fov_deg = 190.0;
  const auto rig = perception::parseKalibrCamchain(readData("fisheye/omninxt/fisheye_cams.yaml"), "camchain", o);
  EXPECT_TRUE(rig.ok()) << rig.error().describe();
  return perception::scaledRig(rig.value(), scale).value();
}

// spec: RENDER-1
RC_GTEST_PROP(CameraRenderer, everyPixelsRangeIsTheRayCastOfItsRay, ()) {
  perception::Rig rig;
  rig.cameras = {genCamera("a"), genCamera("b")};
  CameraRenderConfig cfg;
  cfg.max_range = real(2.0, 12.0);
  const CameraRenderer r = CameraRenderer::create(rig, cfg).value();
  const Eigen::Isometry3d T_W_B = genPose();
  RC_PRE(!test::furnishedRoom().occupiedAt(T_W_B.translation()));
  const RenderedFrame f = r.render(test::furnishedRoom(), T_W_B, 3);
  RC_ASSERT(f.images.size() == 2u && f.range_m.size() == 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    const perception::Camera& cam = rig.cameras[c];
    RC_ASSERT(f.images[c].type() == CV_8U && f.range_m[c].type() == CV_32F);
    RC_ASSERT(f.images[c].cols == 80 && f.images[c].rows == 60 && f.range_m[c].size() == f.images[c].size());
    for (int v = 0; v < 60; ++v)
      for (int u = 0; u < 80; ++u) {
        const float got = f.range_m[c].at<float>(v, u);
        const std::optional<Vec3> ray = cam.model->unproject(perception::Vec2(u, v));
        if (!ray) {
          RC_ASSERT(got == 0.0f);
          RC_ASSERT(f.images[c].at<std::uint8_t>(v, u) == 0);
          continue;
        }
        const Vec3 o = T_W_B * cam.T_B_C.translation();
        const Vec3 d = (T_W_B.linear() * cam.T_B_C.linear() * *ray).normalized();
        const RayHit hit = test::furnishedRoom().castRay(o, d, cfg.max_range);
        RC_ASSERT(std::abs(got - (hit.hit ? hit.range : 0.0)) < 1e-4);
      }
  }
}

// spec: RENDER-1
TEST(CameraRenderer, aWallSquarelyInFrontIsAtItsDistanceAlongEveryRay) {
  // A narrow pinhole camera looking along +x at the room's east wall: every pixel's range times the cosine of its
  // ray's angle to the axis is the distance to the wall's face (the range along the axis).
  perception::Rig rig;
  perception::Camera c;
  c.name = "pin";
  c.model = perception::PinholeModel::make({100, 100, 31.5, 23.5, {}, {64, 48}}).value();
  c.T_B_C.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera z = body x, camera y = -body z
  rig.cameras.push_back(c);
  const CameraRenderer r = CameraRenderer::create(rig, {}).value();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(2.5, 3.6, 2.0);
  const RayHit axis = test::furnishedRoom().castRay(T.translation(), Vec3::UnitX(), 10.0);
  ASSERT_TRUE(axis.hit);
  EXPECT_NEAR(axis.range, 3.5, test::furnishedRoom().resolution());
  const RenderedFrame f = r.render(test::furnishedRoom(), T, 0);
  for (int v = 0; v < 48; ++v)
    for (int u = 0; u < 64; ++u) {
      const Vec3 ray = c.model->unproject(perception::Vec2(u, v)).value();
      EXPECT_NEAR(f.range_m[0].at<float>(v, u) * ray.z(), axis.range, 1e-5) << u << " " << v;
    }
}

// spec: RENDER-2
TEST(CameraRenderer, sameSeedSameFramesAndTheNoiseIsPerFrame) {
  const perception::Rig rig = omninxt(0.125);
  CameraRenderConfig cfg;
  const CameraRenderer a = CameraRenderer::create(rig, cfg).value(), b = CameraRenderer::create(rig, cfg).value();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(3.0, 2.5, 1.2);
  const RenderedFrame fa = a.render(test::furnishedRoom(), T, 7), fb = b.render(test::furnishedRoom(), T, 7),
                      fc = a.render(test::furnishedRoom(), T, 8);
  ASSERT_EQ(fa.images.size(), 4u);
  for (std::size_t c = 0; c < 4; ++c) {
    EXPECT_EQ(cv::norm(fa.images[c], fb.images[c], cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(fa.range_m[c], fb.range_m[c], cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(fa.images[c], fc.images[c], cv::NORM_L1), 0.0) << "frame 8 draws other noise";
    EXPECT_EQ(cv::norm(fa.range_m[c], fc.range_m[c], cv::NORM_INF), 0.0);
  }
  // Without noise, frames differ only by pose: the same pose gives the same images whatever the frame.
  cfg.noise_sigma = 0.0;
  const CameraRenderer q = CameraRenderer::create(rig, cfg).value();
  const RenderedFrame f7 = q.render(test::furnishedRoom(), T, 7), f8 = q.render(test::furnishedRoom(), T, 8);
  for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(cv::norm(f7.images[c], f8.images[c], cv::NORM_INF), 0.0);
  // Another seed: other textures and exposures.
  cfg.seed = 2;
  const CameraRenderer s2 = CameraRenderer::create(rig, cfg).value();
  EXPECT_NE(s2.exposures()[0].gain, q.exposures()[0].gain);
  EXPECT_GT(cv::norm(s2.render(test::furnishedRoom(), T, 7).images[0], f7.images[0], cv::NORM_L1), 0.0);
}

// spec: RENDER-2
TEST(CameraRenderer, twoCamerasOnOneSpotDifferByTheirExposureAndTheNoiseHasItsSigma) {
  // Two identical cameras at one pose: without noise, (grey - offset) / gain agrees between them within rounding;
  // with noise on a world without texture, the difference of the two images has sd sigma sqrt(2) (same albedo).
  perception::Rig rig;
  for (const char* name : {"x", "y"}) {
    perception::Camera c;
    c.name = name;
    c.model = perception::KannalaBrandtModel::make({40, 40, 79.5, 59.5, 0, 0, 0, 0, {160, 120}, 180}).value();
    c.T_B_C.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    rig.cameras.push_back(c);
  }
  CameraRenderConfig cfg;
  cfg.noise_sigma = 0.0;
  cfg.exposure_spread = 0.3;
  cfg.offset_spread = 20.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(2.0, 2.0, 1.5);
  {
    const CameraRenderer r = CameraRenderer::create(rig, cfg).value();
    const Exposure e0 = r.exposures()[0], e1 = r.exposures()[1];
    EXPECT_NE(e0.gain, e1.gain);
    const RenderedFrame f = r.render(test::furnishedRoom(), T, 0);
    std::size_t compared = 0;
    for (int v = 0; v < 120; ++v)
      for (int u = 0; u < 160; ++u) {
        const int g0 = f.images[0].at<std::uint8_t>(v, u), g1 = f.images[1].at<std::uint8_t>(v, u);
        if (g0 == 0 || g0 == 255 || g1 == 0 || g1 == 255) continue;  // clamped
        const double a0 = (g0 - e0.offset) / e0.gain, a1 = (g1 - e1.offset) / e1.gain;
        EXPECT_NEAR(a0, a1, 0.5 / e0.gain + 0.5 / e1.gain + 1e-9);
        ++compared;
      }
    EXPECT_GT(compared, 10000u);
  }
  cfg.noise_sigma = 3.0;
  cfg.textureless_fraction = 1.0;
  const CameraRenderer r = CameraRenderer::create(rig, cfg).value();
  const RenderedFrame f = r.render(test::furnishedRoom(), T, 5);
  const Exposure e0 = r.exposures()[0], e1 = r.exposures()[1];
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) {
      const int g0 = f.images[0].at<std::uint8_t>(v, u), g1 = f.images[1].at<std::uint8_t>(v, u);
      if (g0 == 0 || g1 == 0) continue;
      const double d = (g0 - e0.offset) / e0.gain - (g1 - e1.offset) / e1.gain;
      sum += d;
      sum2 += d * d;
      ++n;
    }
  const double sd = std::sqrt(sum2 / double(n) - (sum / double(n)) * (sum / double(n)));
  const double want = 3.0 * std::hypot(1.0 / e0.gain, 1.0 / e1.gain);
  EXPECT_NEAR(sd, want, 0.1 * want) << n << " pixels";
}

// spec: RENDER-3
RC_GTEST_PROP(CameraRenderer, patchesAreBareWithTheirProbabilityAndTexturedElsewhere, ()) {
  CameraRenderConfig cfg;
  cfg.textureless_fraction = real(0.0, 1.0);
  cfg.patch_size = real(0.3, 2.0);
  cfg.seed = *rc::gen::inRange<std::uint64_t>(0, 1000);
  perception::Rig rig;
  rig.cameras.push_back(genCamera("a"));
  const CameraRenderer r = CameraRenderer::create(rig, cfg).value();
  // Many patches of many surfaces: the bare fraction is the probability (binomial, 4 sigma).
  std::size_t bare = 0;
  const std::size_t n = 2000;
  for (std::size_t k = 0; k < n; ++k) {
    SurfacePoint q{static_cast<int>(k % 3), k % 2 ? 1 : -1, static_cast<std::int64_t>(k % 37), 0.0, 0.0};
    q.s = (static_cast<double>(k / 37) + 0.5) * cfg.patch_size;
    q.t = (static_cast<double>(k % 11) - 5.5) * cfg.patch_size;
    bare += r.textureless(q);
  }
  const double p = cfg.textureless_fraction;
  RC_ASSERT(std::abs(double(bare) / n - p) <= 4.0 * std::sqrt(p * (1 - p) / n) + 1e-9);
  // Within a bare patch the albedo is one grey; a textured patch varies at a fine footprint.
  SurfacePoint q{*rc::gen::inRange(0, 3), *rc::gen::element(-1, 1), *rc::gen::inRange<std::int64_t>(-50, 50), 0, 0};
  q.s = real(-10, 10);
  q.t = real(-10, 10);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 25; ++i) {
    SurfacePoint s = q;
    s.s = (std::floor(q.s / cfg.patch_size) + (i % 5 + 0.5) / 5.0) * cfg.patch_size;
    s.t = (std::floor(q.t / cfg.patch_size) + (i / 5 + 0.5) / 5.0) * cfg.patch_size;
    RC_ASSERT(r.textureless(s) == r.textureless(q));
    const double a = r.albedo(s, 0.005);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  if (r.textureless(q))
    RC_ASSERT(hi == lo);
  else
    RC_ASSERT(hi - lo > 1.0);
  // Octaves finer than two footprints fade: at a footprint of a metre nothing of the finest texture is left.
  if (!r.textureless(q)) {
    SurfacePoint near = q;
    near.s += 0.01;
    RC_ASSERT(std::abs(r.albedo(q, 5.0) - r.albedo(near, 5.0)) < 1e-12);
  }
}

// spec: RENDER-3
TEST(CameraRenderer, theFaceARayEntersNamesTheSurface) {
  // From the room's middle along +x the ray enters the east wall's face x = 6 from below: axis 0, facing -x.
  const Vec3 o(3.0, 3.05, 1.45), d = Vec3::UnitX();
  const RayHit hit = test::furnishedRoom().castRay(o, d, 10.0);
  ASSERT_TRUE(hit.hit);
  const SurfacePoint q = CameraRenderer::surfaceAt(test::furnishedRoom(), o, d, hit.range, hit.cell);
  EXPECT_EQ(q.axis, 0);
  EXPECT_EQ(q.side, -1);
  EXPECT_NEAR(test::furnishedRoom().origin().x() + static_cast<double>(q.plane) * test::furnishedRoom().resolution(),
              6.0, 1e-9);
  EXPECT_NEAR(q.s, 3.05, 1e-9);
  EXPECT_NEAR(q.t, 1.45, 1e-9);
  // Straight down: the floor's top face, facing +z.
  const RayHit down = test::furnishedRoom().castRay(o, -Vec3::UnitZ(), 10.0);
  const SurfacePoint f = CameraRenderer::surfaceAt(test::furnishedRoom(), o, -Vec3::UnitZ(), down.range, down.cell);
  EXPECT_EQ(f.axis, 2);
  EXPECT_EQ(f.side, 1);
  EXPECT_NEAR(test::furnishedRoom().origin().z() + static_cast<double>(f.plane) * test::furnishedRoom().resolution(),
              0.0, 1e-9);
}

// spec: RENDER-1 RENDER-3 STEREO-4
TEST(CameraRenderer, theStereoPipelineMeasuresTheRenderedRoom) {
  // The OmniNxt rig rendered at half its resolution in the room: the pipeline's cloud, compared point by point
  // with the ray cast of its pixel's ray, is within 5 % of the true range for most points at 0.5 to 3 m.
  const perception::Rig rig = omninxt(0.5);
  const CameraRenderer r = CameraRenderer::create(rig, {}).value();
  perception::DepthPipelineConfig pc;
  const perception::DepthPipeline pipe = perception::DepthPipeline::build(rig, pc).value();
  perception::SgbmConfig sc;
  sc.num_disparities = pipe.numDisparities();
  perception::SgbmMatcher sgbm(sc);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Vec3(3.0, 2.6, 1.3);
  const RenderedFrame f = r.render(test::furnishedRoom(), T, 0);
  const perception::DepthFrame d = pipe.process(f.images, sgbm);
  ASSERT_FALSE(d.degraded());
  std::vector<double> rel;
  for (std::size_t k = 0; k < pipe.pairs().size(); ++k) {
    const perception::VirtualPair& p = pipe.pairs()[k];
    for (int v = 0; v < p.height; v += 3)
      for (int u = 0; u < p.width; u += 3) {
        const float got = d.ranges[k].at<float>(v, u);
        if (got == 0.0f) continue;
        const Vec3 o = T * p.c_left_B;
        const Vec3 dir = (T.linear() * p.R_B_V * p.rayV(u, v)).normalized();
        const RayHit hit = test::furnishedRoom().castRay(o, dir, 10.0);
        if (!hit.hit || hit.range < 0.5 || hit.range > 3.0) continue;
        rel.push_back(std::abs(got - hit.range) / hit.range);
      }
  }
  ASSERT_GT(rel.size(), 2000u);
  std::sort(rel.begin(), rel.end());
  const double median = rel[rel.size() / 2], p90 = rel[rel.size() * 9 / 10];
  std::printf("rendered room, %zu points at 0.5-3 m: relative error median %.4f, p90 %.4f\n", rel.size(), median, p90);
  EXPECT_LT(median, 0.02);
  EXPECT_LT(p90, 0.08);
}

// spec: RENDER-2
TEST(CameraRenderer, badConfigsAndRigsAreNamed) {
  CameraRenderConfig cfg;
  cfg.textureless_fraction = 1.5;
  EXPECT_EQ(CameraRenderer::create(omninxt(0.125), cfg).error().where, "textureless_fraction");
  cfg = {};
  cfg.exposure_spread = 1.0;
  EXPECT_EQ(CameraRenderer::create(omninxt(0.125), cfg).error().where, "exposure_spread");
  perception::Rig empty;
  EXPECT_FALSE(CameraRenderer::create(empty, {}).ok());
}

}  // namespace
}  // namespace omnitopo::sim
