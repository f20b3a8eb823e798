// Calibration readers (spec/perception.md CALIB-*) on the real calibrations in data/fisheye, and their errors
// on broken copies of them: each names the file, the line and the field.

#include <cmath>
#include <numbers>
#include <regex>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/perception/itbt_config.h"
#include "omnitopo/perception/kalibr_camchain.h"
#include "omnitopo/perception/ocam_model.h"
#include "property_tests/perception/data_files.h"

using namespace omnitopo;
using namespace omnitopo::perception;
using namespace omnitopo::perception::testing;

namespace {
constexpr double kPi = std::numbers::pi;

/// Text with the first occurrence of `from` replaced by `to` (the test fails if there is none).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// 1-based line of the first occurrence of `what` in text.
int lineOf(const std::string& text, const std::string& what) {
  const std::size_t at = text.find(what);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// The line number in an Error's where ("file:line:column").
int errorLine(const Error& e) {
  std::smatch m;
  const std::regex re(R"(:(\d+):\d+$)");
  return std::regex_search(e.where, m, re) ? std::stoi(m[1]) : -1;
}

double azimuthDeg(const Vec3& v) { return std::atan2(v.y(), v.x()) * 180.0 / kPi; }
}  // namespace

// spec: CALIB-1 CALIB-3
TEST(ItbtConfig, readsTheRealRig) {
  const std::string text = readFisheyeText("itbt_sample/config.yaml");
  ASSERT_FALSE(text.empty());
  const Result<Rig> rig = parseItbtConfig(text, "config.yaml");
  ASSERT_TRUE(rig.ok()) << rig.error().describe();
  ASSERT_EQ(rig.value().cameras.size(), 4u);
  const double want_az[4] = {-45.0, -135.0, 135.0, 45.0};  // cam1..cam4 look out at the rig's corners
  for (std::size_t i = 0; i < 4; ++i) {
    const Camera& c = rig.value().cameras[i];
    EXPECT_EQ(c.name, "cam" + std::to_string(i + 1));
    EXPECT_EQ(c.model->kind(), "ocam");
    EXPECT_NEAR(c.model->maxAngle(), 110.0 * kPi / 180.0, 1e-12);
    EXPECT_EQ(c.model->imageSize(), (ImageSize{1600, 1532}));
    const Vec3 axis_B = c.T_B_C.linear() * Vec3::UnitZ();
    const Vec3 down_B = c.T_B_C.linear() * Vec3::UnitY();
    EXPECT_LT(std::abs(axis_B.z()), 0.06) << c.name << " looks level";
    EXPECT_GT(-down_B.z(), 0.99) << c.name << ": image down is body down (z up)";
    EXPECT_NEAR(std::remainder(azimuthDeg(axis_B) - want_az[i], 360.0), 0.0, 10.0) << c.name;
    // Each camera sits at its corner and looks outwards from the rig's centre.
    EXPECT_NEAR(c.T_B_C.translation().norm(), 0.209, 0.005);
    EXPECT_GT(c.T_B_C.translation().normalized().dot(axis_B), 0.95);
  }
}

// spec: CAM-2
TEST(ItbtConfig, inversePolynomialIsAStartingPointWithinFivePixels) {
  const Result<Rig> rig = parseItbtConfig(readFisheyeText("itbt_sample/config.yaml"), "config.yaml");
  ASSERT_TRUE(rig.ok());
  for (const Camera& c : rig.value().cameras) {
    const auto& ocam = dynamic_cast<const OCamModel&>(*c.model);
    double worst = 0.0;
    for (int i = 0; i <= 1100; ++i) {
      const double phi = c.model->maxAngle() * i / 1100.0;
      double rho_fit = 0.0;
      for (std::size_t k = ocam.params().inv_poly.size(); k-- > 0;)
        rho_fit = rho_fit * (phi - kPi / 2) + ocam.params().inv_poly[k];
      const Vec2 uv = *c.model->project(Vec3(std::sin(phi), 0.0, std::cos(phi)));
      // Undo the affine map to get the model's rho.
      const OCamParams& o = ocam.params();
      const double row = uv.y() - o.center_row, col = uv.x() - o.center_col, det = o.c - o.d * o.e;
      const double rho = std::hypot((row - o.d * col) / det, (-o.e * row + o.c * col) / det);
      worst = std::max(worst, std::abs(rho - rho_fit));
    }
    std::printf("%s: inverse polynomial vs exact projection, worst radius error %.3f px\n", c.name.c_str(), worst);
    EXPECT_LT(worst, 5.0) << c.name;
    // Round trip over the whole image on a 25-pixel grid.
    int n = 0;
    for (int v = 0; v < 1532; v += 25)
      for (int u = 0; u < 1600; u += 25)
        if (const std::optional<Vec3> ray = c.model->unproject(Vec2(u, v))) {
          ++n;
          EXPECT_LT((*c.model->project(*ray) - Vec2(u, v)).norm(), 1e-6);
        }
    EXPECT_GT(n, 2000) << c.name << ": most of the image is within 220 degrees";
  }
}

// spec: CALIB-1 CALIB-2
TEST(KalibrCamchain, readsTheOmniNxtRigBothWays) {
  const std::string text = readFisheyeText("omninxt/fisheye_cams.yaml");
  const Result<Rig> rig = parseKalibrCamchain(text, "fisheye_cams.yaml");
  ASSERT_TRUE(rig.ok()) << rig.error().describe();
  EXPECT_EQ(rig.value().body_frame, "imu");
  ASSERT_EQ(rig.value().cameras.size(), 4u);
  for (const Camera& c : rig.value().cameras) {
    EXPECT_EQ(c.model->kind(), "mei");
    EXPECT_EQ(c.model->imageSize(), (ImageSize{1280, 720}));
    EXPECT_GT(c.model->maxAngle(), 100.0 * kPi / 180.0) << c.name << " sees beyond 200 degrees";
    const Vec3 axis_B = c.T_B_C.linear() * Vec3::UnitZ();
    EXPECT_LT(std::abs(axis_B.z()), 0.05) << c.name;
  }
  // Without T_cam_imu the same file chains T_cn_cnm1 from cam0. The file's two routes are two calibrations
  // (camera-only and camera-IMU) and differ by up to 2.3 cm and 1.5 degrees; they agree within 3 cm and 2 deg.
  std::string chained;
  std::istringstream in(text);
  bool skipping = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  T_cam_imu:", 0) == 0) {
      skipping = true;
      continue;
    }
    if (skipping && line.rfind("  - ", 0) != 0 && line.rfind("    - ", 0) != 0) skipping = false;
    if (!skipping) chained += line + "\n";
  }
  const Result<Rig> rig2 = parseKalibrCamchain(chained, "chained.yaml");
  ASSERT_TRUE(rig2.ok()) << rig2.error().describe();
  EXPECT_EQ(rig2.value().body_frame, "cam0");
  const Eigen::Isometry3d T_C0_B = rig.value().cameras[0].T_B_C.inverse();
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Isometry3d a = T_C0_B * rig.value().cameras[i].T_B_C;
    const Eigen::Isometry3d& b = rig2.value().cameras[i].T_B_C;
    const double dt = (a.translation() - b.translation()).norm();
    const double dr = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / kPi;
    std::printf("cam%zu: T_cam_imu and chained T_cn_cnm1 differ by %.4f m, %.3f deg\n", i, dt, dr);
    EXPECT_LT(dt, 0.03) << i;
    EXPECT_LT(dr, 2.0) << i;
  }
}

// spec: CALIB-1
TEST(KalibrCamchain, readsEveryOmniNxtFile) {
  for (const char* f : {"omninxt/camera.yaml", "omninxt/quad_cam_calib-camchain-imucam.yaml",
                        "omninxt/stereo_calib_0_1_240_320.yaml", "omninxt/stereo_calib_1_2_240_320.yaml",
                        "omninxt/stereo_calib_2_3_240_320.yaml", "omninxt/stereo_calib_3_0_240_320.yaml"}) {
    const Result<Rig> rig = parseKalibrCamchain(readFisheyeText(f), f);
    EXPECT_TRUE(rig.ok()) << f << ": " << (rig.ok() ? "" : rig.error().describe());
  }
  const Result<Rig> pair = parseKalibrCamchain(readFisheyeText("omninxt/stereo_calib_0_1_240_320.yaml"), "s");
  ASSERT_TRUE(pair.ok());
  EXPECT_EQ(pair.value().body_frame, "cam0");
  EXPECT_EQ(pair.value().cameras[1].model->kind(), "pinhole");
  // The right view is 0.14 m along +x of the left one (T_cn_cnm1 holds the left origin at x = -0.14).
  EXPECT_NEAR(pair.value().cameras[1].T_B_C.translation().x(), 0.1405, 0.001);
}

// spec: CALIB-1
TEST(KalibrCamchain, errorsNameFileLineAndField) {
  const std::string text = readFisheyeText("omninxt/fisheye_cams.yaml");
  struct Case {
    std::string from, to, field;
  };
  const Case cases[] = {
      {"  camera_model: omni\n  distortion_coeffs:\n  - -0.21310551577612316",
       "  camera_model: eucm\n  distortion_coeffs:\n  - -0.21310551577612316", "cam1.camera_model"},
      {"  - 2.009990066957194\n", "  - two\n", "cam2.intrinsics[0]"},
      {"  - 2.096136453950793\n", "", "cam3.intrinsics"},
      {"  distortion_model: radtan\n  intrinsics:\n  - 2.013053959041211",
       "  distortion_model: fov\n  intrinsics:\n  - 2.013053959041211", "cam0.distortion_model"},
      {"  rostopic: CAM_B", "  rostopic: CAM_B\n  colour: red", "cam1"},
      {"  - - -0.7085962493161226", "  - - -0.9085962493161226", "cam1.T_cam_imu"},
      {"  - 1280\n  - 720\n  rostopic: CAM_C", "  - 1280.5\n  - 720\n  rostopic: CAM_C", "cam2.resolution"},
      {"  - 1098.3466090191218", "  - -1098.3466090191218", "cam0.intrinsics"},
  };
  for (const Case& c : cases) {
    const std::string bad = replaced(text, c.from, c.to);
    const Result<Rig> rig = parseKalibrCamchain(bad, "fisheye_cams.yaml");
    ASSERT_FALSE(rig.ok()) << c.field;
    const Error& e = rig.error();
    EXPECT_NE(e.where.find("fisheye_cams.yaml:"), std::string::npos) << e.describe();
    EXPECT_NE(e.message.find("'" + c.field), std::string::npos) << e.describe();
    EXPECT_GT(errorLine(e), 0) << e.describe();
  }
  // The line is the line of the bad value.
  const std::string bad = replaced(text, "  - 2.009990066957194\n", "  - two\n");
  EXPECT_EQ(errorLine(parseKalibrCamchain(bad, "f").error()), lineOf(bad, "  - two"));
  // cam0 missing: the cameras must be numbered without gaps.
  const Result<Rig> gap = parseKalibrCamchain(replaced(text, "cam0:", "cam9:"), "f");
  ASSERT_FALSE(gap.ok());
  EXPECT_NE(gap.error().message.find("without gaps"), std::string::npos) << gap.error().describe();
  // Chained extrinsics need T_cn_cnm1 on every camera after cam0.
  const Result<Rig> pair = parseKalibrCamchain(
      replaced(readFisheyeText("omninxt/stereo_calib_0_1_240_320.yaml"), "T_cn_cnm1", "T_cam_imu"), "s.yaml");
  ASSERT_FALSE(pair.ok());
  EXPECT_NE(pair.error().message.find("'cam1'"), std::string::npos) << pair.error().describe();
  EXPECT_FALSE(parseKalibrCamchain("cam0: [1, 2", "f").ok());
  EXPECT_FALSE(parseKalibrCamchain("", "f").ok());
  EXPECT_FALSE(parseKalibrCamchain(std::string(100, '['), "f").ok());
}

// spec: CALIB-1
TEST(ItbtConfig, errorsNameFileLineAndField) {
  const std::string text = readFisheyeText("itbt_sample/config.yaml");
  struct Case {
    std::string from, to, field;
  };
  const Case cases[] = {
      {"        5,\n        -392.21983020642324", "        4,\n        -392.21983020642324", "cameras[0].poly"},
      {"        -392.21983020642324", "        392.21983020642324", "cameras[0].poly"},
      {"    center: [793.1, 817.845]", "    center: [793.1]", "cameras[1].center"},
      {"    affine: [1.00032, -0.00668755, 0.00648385]", "    affine: [0.0, 1.0, 0.0]", "cameras[2].affine"},
      {"    max_fov: 220.0\n  - cam_id: 2", "    max_fov: 400.0\n  - cam_id: 2", "cameras[0].max_fov"},
      {"    model: ocam\n    poly:\n      [\n        5,\n        -393.26",
       "    model: kb\n    poly:\n      [\n        5,\n        -393.26", "cameras[1].model"},
      {"    invalid_mask: mask4.png", "    invalid_mask: mask4.png\n    gamma: 2.2", "cameras[3]"},
      {"        0.14722476953097846,\n", "", "cameras[0].pose"},
      {"  - cam_id: 2", "  - cam_id: 1", "cameras[1].cam_id"},
  };
  for (const Case& c : cases) {
    const Result<Rig> rig = parseItbtConfig(replaced(text, c.from, c.to), "config.yaml");
    ASSERT_FALSE(rig.ok()) << c.field;
    const Error& e = rig.error();
    EXPECT_NE(e.where.find("config.yaml:"), std::string::npos) << e.describe();
    EXPECT_NE(e.message.find("'" + c.field), std::string::npos) << e.describe();
    EXPECT_GT(errorLine(e), 0) << e.describe();
  }
  const std::string bad = replaced(text, "    center: [793.1, 817.845]", "    center: [793.1]");
  EXPECT_EQ(errorLine(parseItbtConfig(bad, "c").error()), lineOf(bad, "    center: [793.1]"));
  EXPECT_FALSE(parseItbtConfig("cameras: []", "c").ok());
  EXPECT_FALSE(parseItbtConfig("cameras: [ {", "c").ok());
}

// spec: CALIB-1
RC_GTEST_PROP(CalibrationReaders, noMutationCrashesOrYieldsAnInvalidRig, ()) {
  static const std::string itbt = readFisheyeText("itbt_sample/config.yaml");
  static const std::string kalibr = readFisheyeText("omninxt/fisheye_cams.yaml");
  const bool use_itbt = *rc::gen::arbitrary<bool>();
  std::string text = use_itbt ? itbt : kalibr;
  const int edits = *rc::gen::inRange(1, 6);
  for (int i = 0; i < edits; ++i) {
    const std::size_t at = *rc::gen::inRange<std::size_t>(0, text.size());
    const char c = *rc::gen::element('0', '9', '-', '.', 'e', ':', ' ', '\n', '[', ']', ',', 'x');
    if (*rc::gen::arbitrary<bool>())
      text[at] = c;
    else
      text.erase(at, 1);
  }
  const Result<Rig> rig = use_itbt ? parseItbtConfig(text, "m.yaml") : parseKalibrCamchain(text, "m.yaml");
  if (rig.ok()) {
    RC_ASSERT(checkRig(rig.value()).ok());
  } else {
    RC_ASSERT(rig.error().where.rfind("m.yaml", 0) == 0);
    RC_ASSERT(!rig.error().message.empty());
  }
}
