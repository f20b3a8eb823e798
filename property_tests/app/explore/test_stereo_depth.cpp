// Flying on stereo depth (app/explore/depth_source.h): the stereo source renders the rig, runs the pipeline and
// hands the planner its cloud; coverage is still scored by the ray-cast sensor's noise-free rays; the same seed
// gives the same frames and the same flight bit for bit; the config's depth section and its errors.

#include <gtest/gtest.h>

#include "omnitopo/app/explore/depth_source.h"
#include "omnitopo/app/explore/run_config.h"
#include "omnitopo/app/explore/simulation.h"
#include "omnitopo/harness/clock.h"
#include "omnitopo/sim/world_yaml.h"

using namespace omnitopo;

namespace {

std::string omninxt() { return std::string(OMNITOPO_DATA_DIR) + "/fisheye/omninxt/fisheye_cams.yaml"; }

// A 12 x 6 x 2.5 m room with a block 2 m east of the start, floor and ceiling closed.
sim::World room() {
  const std::string yaml = R"(
name: stereo_room
bounds: {min: [0, 0, 0], max: [12, 6, 2.5]}
start: [1.5, 3.0, 1.2]
obstacles:
  - box: {min: [-0.2, -0.2, -0.2], max: [12.2, 6.2, 0.0]}
  - box: {min: [-0.2, -0.2, 2.5], max: [12.2, 6.2, 2.7]}
  - box: {min: [-0.2, -0.2, -0.2], max: [12.2, 0.0, 2.7]}
  - box: {min: [-0.2, 6.0, -0.2], max: [12.2, 6.2, 2.7]}
  - box: {min: [-0.2, -0.2, -0.2], max: [0.0, 6.2, 2.7]}
  - box: {min: [12.0, -0.2, -0.2], max: [12.2, 6.2, 2.7]}
  - box: {min: [3.5, 2.0, 0.0], max: [7.5, 4.0, 2.5]}
)";
  return sim::parseWorld(yaml, "stereo_room.yaml", ".").value();
}

explore::RunConfig stereoConfig() {
  explore::RunConfig cfg = explore::defaultRunConfig();
  cfg.depth.source = explore::DepthKind::Stereo;
  cfg.depth.stereo.rig = omninxt();
  // A quarter of the calibrated resolution keeps the test short; flights use half (the default).
  cfg.depth.stereo.render_scale = 0.25;
  return cfg;
}

struct Flight {
  explore::RunRecord rec;
};

Flight fly(const explore::RunConfig& cfg) {
  const sim::World w = room();
  auto gt = sim::GroundTruth::build(w, cfg.ground_truth).value();
  sim::CoverageTracker tracker(gt, sim::computeReachable(gt, w.start, cfg.vehicle.radius).value());
  planner::ExplorerConfig ec = cfg.explorer;
  ec.graph.bounds = Box{w.bounds.min, w.bounds.max};
  planner::Explorer explorer = planner::Explorer::create(ec, cfg.vehicle, harness::steadySeconds).value();
  auto counts = [&] { return std::make_pair(explorer.graph().waypointCount(), explorer.graph().frontierCount()); };
  auto rec = explore::simulate(w, gt, tracker, explorer, cfg, counts);
  EXPECT_TRUE(rec.ok()) << (rec.ok() ? "" : rec.error().describe());
  return {rec.value()};
}

}  // namespace

// spec: RENDER-2 STEREO-6
TEST(StereoDepth, framesAreTheSameForTheSameSeedAndCoverageIsTheRaycastOnes) {
  const explore::RunConfig cfg = stereoConfig();
  const sim::World w = room();
  auto gt = sim::GroundTruth::build(w, cfg.ground_truth).value();
  const auto reachable = sim::computeReachable(gt, w.start, cfg.vehicle.radius).value();
  sim::CoverageTracker ta(gt, reachable), tb(gt, reachable), tr(gt, reachable);
  auto a = explore::makeDepthSource(cfg.depth, cfg.sensor).value();
  auto b = explore::makeDepthSource(cfg.depth, cfg.sensor).value();
  auto r = explore::makeDepthSource(explore::DepthConfig{}, cfg.sensor).value();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = w.start;
  for (int i = 0; i < 3; ++i) {
    T.translation().x() += 0.2;
    const Frame fa = a->capture(gt, T, 0.1 * i, &ta), fb = b->capture(gt, T, 0.1 * i, &tb);
    r->capture(gt, T, 0.1 * i, &tr);
    ASSERT_GT(fa.points_B.size(), 1000u);
    ASSERT_EQ(fa.points_B.size(), fb.points_B.size());
    for (std::size_t k = 0; k < fa.points_B.size(); ++k) ASSERT_EQ(fa.points_B[k], fb.points_B[k]) << k;
    for (const Point3f& p : fa.points_B) {
      ASSERT_LE(p.norm(), cfg.sensor.d_max * (1 + 1e-5));
      ASSERT_GE(p.norm(), cfg.depth.stereo.pipeline.confidence.min_range * (1 - 1e-5));
    }
  }
  EXPECT_EQ(ta.coverage(), tr.coverage());
  EXPECT_GT(ta.coverage(), 0.0);
  EXPECT_EQ(a->stats().frames, 3u);
  EXPECT_GT(a->stats().counts.kept, 1000u);
}

// spec: RENDER-2 STEREO-6
TEST(StereoDepth, aShortFlightIsSafeAndRepeatsBitForBit) {
  explore::RunConfig cfg = stereoConfig();
  cfg.sim.max_sim_time_s = 12.0;
  const Flight one = fly(cfg), two = fly(cfg);
  EXPECT_EQ(one.rec.collisions, 0u);
  EXPECT_GT(one.rec.coverage, 0.2);
  EXPECT_GT(one.rec.path_length_m, 2.0);
  ASSERT_EQ(one.rec.flown.size(), two.rec.flown.size());
  for (std::size_t i = 0; i < one.rec.flown.size(); ++i) ASSERT_EQ(one.rec.flown[i], two.rec.flown[i]) << i;
  EXPECT_EQ(one.rec.coverage, two.rec.coverage);
  EXPECT_EQ(one.rec.depth.frames, one.rec.iterations);
}

TEST(StereoDepth, theDepthSectionAndItsErrors) {
  const std::string rig = omninxt();
  const auto cfg = explore::parseRunConfig("depth:\n  source: stereo\n  stereo:\n    rig: " + rig +
                                               "\n    render_scale: 0.25\n    render: {textureless_fraction: 0.3}\n",
                                           "c.yaml");
  ASSERT_TRUE(cfg.ok()) << cfg.error().describe();
  EXPECT_EQ(cfg.value().depth.source, explore::DepthKind::Stereo);
  EXPECT_EQ(cfg.value().depth.stereo.render.textureless_fraction, 0.3);
  const auto unknown = explore::parseRunConfig("depth:\n  source: stereo\n  stereo: {rigg: x}\n", "c.yaml");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().where.find("depth.stereo.rigg"), std::string::npos) << unknown.error().where;
  const auto bad = explore::parseRunConfig("depth:\n  source: lidar\n", "c.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("raycast, stereo"), std::string::npos);
  const auto frac =
      explore::parseRunConfig("depth:\n  source: stereo\n  stereo: {render: {textureless_fraction: 2}}\n", "c.yaml");
  ASSERT_FALSE(frac.ok());
  EXPECT_NE(frac.error().where.find("depth.stereo.render.textureless_fraction"), std::string::npos)
      << frac.error().where;
  // The rig file is read when the source is made: a missing one is named.
  explore::DepthConfig d;
  d.source = explore::DepthKind::Stereo;
  d.stereo.rig = "/no/such/camchain.yaml";
  EXPECT_EQ(explore::makeDepthSource(d, {}).error().where, "/no/such/camchain.yaml");
  d.stereo.rig.clear();
  EXPECT_EQ(explore::makeDepthSource(d, {}).error().where, "stereo.rig");
  // A scale that does not give whole pixels of the 1280 x 720 calibration.
  d.stereo.rig = rig;
  d.stereo.render_scale = 0.33;
  EXPECT_NE(explore::makeDepthSource(d, {}).error().where.find("stereo.render_scale"), std::string::npos);
}
