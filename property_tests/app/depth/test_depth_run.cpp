// `omnitopo depth` (app/depth): the cloud files read back, the panorama puts each point in its cell, and a run on
// the real ITBT frames writes its files, reports a camera that dropped out or does not decode, and refuses input
// it cannot use with the name of what is wrong.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "omnitopo/app/depth/depth_run.h"
#include "omnitopo/sim/pcd.h"
#include "property_tests/cli_run.h"

using namespace omnitopo;
using namespace omnitopo::depth;

namespace {

std::string itbt(const std::string& rel) { return std::string(OMNITOPO_DATA_DIR) + "/fisheye/itbt_sample/" + rel; }

std::filesystem::path freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("omnitopo_depth_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

DepthRunOptions itbtRun(const std::string& out) {
  DepthRunOptions o;
  o.rig = itbt("config.yaml");
  for (int c = 1; c <= 4; ++c) o.images.push_back(itbt("cam" + std::to_string(c) + "/00001.png"));
  o.out_dir = out;
  return o;
}

}  // namespace

// spec: STEREO-6
TEST(CloudFiles, pcdReadsBackAndPlySaysWhatItHolds) {
  const std::vector<Point3f> pts = {{1.0f, -2.0f, 0.5f}, {0.25f, 3.5f, -1.0f}, {-4.0f, 0.0f, 2.0f}};
  const std::vector<std::uint8_t> cam = {0, 3, 1};
  const Result<sim::PointCloud> back = sim::parsePcd(pcdBytes(pts, cam), "cloud.pcd");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  ASSERT_EQ(back.value().points.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(back.value().points[i], pts[i]);
  const std::string ply = plyBytes(pts, cam);
  const std::size_t end = ply.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  EXPECT_NE(ply.find("element vertex 3\n"), std::string::npos);
  EXPECT_EQ(ply.size() - (end + 11), 3u * 13u);
  EXPECT_EQ(static_cast<std::uint8_t>(ply[end + 11 + 13 + 12]), 3);  // the second point's camera byte
}

TEST(CloudFiles, thePanoramaKeepsTheNearestPointOfEachCell) {
  PanoramaConfig cfg;
  auto at = [](double az_deg, double el_deg, double r) {
    const double a = az_deg * std::numbers::pi / 180, e = el_deg * std::numbers::pi / 180;
    return Point3f(static_cast<float>(r * std::cos(e) * std::cos(a)), static_cast<float>(r * std::cos(e) * std::sin(a)),
                   static_cast<float>(r * std::sin(e)));
  };
  const std::vector<Point3f> pts = {at(90.2, 10.2, 3.0), at(90.3, 10.3, 2.0), at(-179.9, -59.9, 4.0),
                                    at(0.0, 75.0, 1.0)};
  const cv::Mat p = rangePanorama(pts, cfg);
  ASSERT_EQ(p.cols, 720);
  ASSERT_EQ(p.rows, 240);
  // Azimuth 90.2 deg: column floor((180 - 90.2) / 0.5) = 179; elevation 10.2: row floor((60 - 10.2) / 0.5) = 99.
  EXPECT_NEAR(p.at<float>(99, 179), 2.0f, 1e-5);
  EXPECT_NEAR(p.at<float>(239, 719), 4.0f, 1e-5);
  EXPECT_EQ(cv::countNonZero(p), 2) << "the point at elevation 75 is outside the band";
  const cv::Mat mm = millimetrePanorama(p);
  EXPECT_EQ(mm.type(), CV_16U);
  EXPECT_EQ(mm.at<std::uint16_t>(99, 179), 2000);
  const cv::Mat colour = colourPanorama(p, 5.0);
  EXPECT_EQ(colour.type(), CV_8UC3);
  EXPECT_EQ(colour.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_NE(colour.at<cv::Vec3b>(99, 179), cv::Vec3b(0, 0, 0));
}

// spec: STEREO-6 STEREO-7
TEST(DepthRun, itbtFrameGivesACloudAPanoramaAndItsReport) {
  const auto dir = freshDir("itbt");
  const Result<nlohmann::json> r = runDepth(itbtRun(dir.string()));
  ASSERT_TRUE(r.ok()) << r.error().describe();
  const nlohmann::json& j = r.value();
  EXPECT_FALSE(j["degraded"].get<bool>());
  EXPECT_GT(j["points"].get<std::size_t>(), 20000u);
  EXPECT_EQ(j["num_disparities"].get<int>(), 128) << "ITBT's 0.29 m pairs reach 0.3 m with 144, capped at 128";
  EXPECT_EQ(j["pairs"].size(), 4u);
  EXPECT_TRUE(j["blind_azimuth_deg"].empty());
  for (const char* f : {"cloud.pcd", "cloud.ply", "depth_panorama.png", "depth_panorama_mm.png", "depth.json"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / f)) << f;
  const Result<sim::PointCloud> pcd = sim::readPcdFile((dir / "cloud.pcd").string());
  ASSERT_TRUE(pcd.ok());
  EXPECT_EQ(pcd.value().points.size(), j["points"].get<std::size_t>());
  const cv::Mat mm = cv::imread((dir / "depth_panorama_mm.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(mm.type(), CV_16U);
  // The 16-bit panorama is the cloud's: the same cells have depth, each within a millimetre.
  const cv::Mat want = rangePanorama(pcd.value().points, PanoramaConfig{});
  EXPECT_EQ(cv::countNonZero(mm), cv::countNonZero(want));
  EXPECT_GT(cv::countNonZero(mm), 10000);
  cv::Mat want_mm;
  want.convertTo(want_mm, CV_64F, 1000.0);
  cv::Mat got_mm;
  mm.convertTo(got_mm, CV_64F);
  EXPECT_LE(cv::norm(got_mm, want_mm, cv::NORM_INF), 1.0);
}

// spec: STEREO-6
TEST(DepthRun, aMissingOrUndecodableCameraIsReportedAndItsSectorsBlind) {
  const auto dir = freshDir("degraded");
  std::filesystem::create_directories(dir);
  const std::string junk = (dir / "junk.png").string();
  std::ofstream(junk) << "not a png";
  for (const std::string& bad : {std::string("-"), junk}) {
    DepthRunOptions o = itbtRun((dir / "out").string());
    o.images[1] = bad;
    const Result<nlohmann::json> r = runDepth(o);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const nlohmann::json& j = r.value();
    EXPECT_TRUE(j["degraded"].get<bool>());
    EXPECT_EQ(j["cameras"][1]["state"], "missing");
    if (bad == junk) {
      EXPECT_NE(j["cameras"][1]["message"].get<std::string>().find("junk.png"), std::string::npos);
    }
    int ran = 0;
    for (const auto& p : j["pairs"]) ran += p["ran"].get<bool>();
    EXPECT_EQ(ran, 2);
    ASSERT_EQ(j["blind_azimuth_deg"].size(), 1u);
  }
}

TEST(DepthRun, unusableInputIsAnErrorNamingIt) {
  const auto dir = freshDir("errors");
  DepthRunOptions o = itbtRun(dir.string());
  o.images.pop_back();
  EXPECT_EQ(runDepth(o).error().where, "images");
  o = itbtRun(dir.string());
  o.images[2] = itbt("cam3/no_such_frame.png");
  EXPECT_EQ(runDepth(o).error().where, o.images[2]);
  o = itbtRun(dir.string());
  o.rig = itbt("no_such_config.yaml");
  EXPECT_EQ(runDepth(o).error().where, o.rig);
  // A corrupt calibration: the reader names the file and line.
  std::filesystem::create_directories(dir);
  const std::string bad = (dir / "bad.yaml").string();
  std::ofstream(bad) << "cam0:\n  camera_model: omni\n  intrinsics: [1, 2]\n";
  const Result<nlohmann::json> r = runDepth([&] {
    DepthRunOptions b = itbtRun(dir.string());
    b.rig = bad;
    b.images = {"-"};
    return b;
  }());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().where.find("bad.yaml:"), std::string::npos) << r.error().describe();
}

TEST(DepthCli, runsOnTheItbtFrameAndFailsClearly) {
  const auto dir = freshDir("cli");
  std::string args = "depth --rig '" + itbt("config.yaml") + "' --out '" + dir.string() + "' --format ply";
  for (int c = 1; c <= 4; ++c) args += " '" + itbt("cam" + std::to_string(c) + "/00002.png") + "'";
  const cli_run::CliRun ok = cli_run::runOmnitopo(args, true);
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("points from 4 of 4 pairs"), std::string::npos) << ok.output;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "cloud.ply"));
  EXPECT_FALSE(std::filesystem::exists(dir / "cloud.pcd"));
  const cli_run::CliRun bad = cli_run::runOmnitopo("depth --rig '" + itbt("config.yaml") + "' --out x a.png", true);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("4 cameras but 1 images"), std::string::npos) << bad.output;
}
