// End-to-end runs on small worlds: sensor → explorer → vehicle, scored from ground truth (spec/planner.md).

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "omnitopo/app/explore/run_report.h"
#include "omnitopo/app/explore/simulation.h"
#include "omnitopo/harness/clock.h"
#include "omnitopo/sim/builtin_worlds.h"
#include "omnitopo/sim/world_generator.h"
#include "omnitopo/sim/world_yaml.h"

using namespace omnitopo;

namespace {

struct Outcome {
  explore::RunRecord rec;
  nlohmann::json report;
  planner::ExplorerStats stats;
};

// Wraps a policy and blanks the points of the first `frames` frames within ±half_deg of a bearing: wrong depth
// that shows an opening where there is a wall.
class BlindWedge : public planner::ExplorationPolicy {
 public:
  BlindWedge(planner::ExplorationPolicy& inner, double bearing_deg, double half_deg, int frames)
      : inner_(inner),
        bearing_(bearing_deg * std::numbers::pi / 180),
        half_(half_deg * std::numbers::pi / 180),
        frames_(frames) {}
  Result<planner::Step> step(const Frame& frame) override {
    if (seen_++ >= frames_) return inner_.step(frame);
    Frame f = frame;
    std::erase_if(f.points_B, [&](const Point3f& p) {
      const double d = std::remainder(std::atan2(p.y(), p.x()) - bearing_, 2 * std::numbers::pi);
      return std::abs(d) < half_;
    });
    return inner_.step(f);
  }
  std::string name() const override { return inner_.name(); }

 private:
  planner::ExplorationPolicy& inner_;
  double bearing_, half_;
  int frames_, seen_ = 0;
};

Outcome runIn(const sim::World& world, explore::RunConfig cfg, int blind_frames = 0) {
  auto gt = sim::GroundTruth::build(world, cfg.ground_truth).value();
  sim::CoverageTracker tracker(gt, sim::computeReachable(gt, world.start, cfg.vehicle.radius).value());
  cfg.explorer.graph.bounds = Box{world.bounds.min, world.bounds.max};
  planner::Explorer explorer = planner::Explorer::create(cfg.explorer, cfg.vehicle, harness::steadySeconds).value();
  BlindWedge policy(explorer, 0.0, 12.0, blind_frames);
  auto counts = [&] { return std::make_pair(explorer.graph().waypointCount(), explorer.graph().frontierCount()); };
  auto rec = explore::simulate(world, gt, tracker, policy, cfg, counts);
  EXPECT_TRUE(rec.ok());
  Outcome r{rec.value(), explore::topoReport(world.name, cfg.sensor.seed, rec.value(), explorer), explorer.stats()};
  return r;
}

// A 12 x 6 m room with a thick block 2 m east of the start.
sim::World roomWithBlock() {
  const std::string yaml = R"(
name: room_with_block
bounds: {min: [0, 0, 0], max: [12, 6, 2]}
start: [1.5, 3.0, 1.0]
obstacles:
  - box: {min: [-0.1, -0.1, -0.5], max: [12.1, 0.0, 2.5]}
  - box: {min: [-0.1, 6.0, -0.5], max: [12.1, 6.1, 2.5]}
  - box: {min: [-0.1, -0.1, -0.5], max: [0.0, 6.1, 2.5]}
  - box: {min: [12.0, -0.1, -0.5], max: [12.1, 6.1, 2.5]}
  - box: {min: [3.5, 2.0, -0.5], max: [7.5, 4.0, 2.5]}
)";
  return sim::parseWorld(yaml, "room_with_block.yaml", ".").value();
}

}  // namespace

// spec: EXPL-1 EXPL-4
TEST(ExploreEndToEnd, corridorWorldIsExploredWithoutCollision) {
  explore::RunConfig cfg = explore::defaultRunConfig();
  cfg.sim.max_sim_time_s = 300;
  const Outcome r = runIn(sim::makeBuiltinWorld("corridor", 1).value(), cfg);
  EXPECT_TRUE(r.rec.finished);
  EXPECT_EQ(r.rec.collisions, 0u);
  EXPECT_GE(r.rec.coverage, 0.9);
  EXPECT_LE(r.rec.max_speed, cfg.vehicle.v_max * 1.001);
  EXPECT_LE(r.rec.max_acc, cfg.vehicle.a_max * 1.05);
  EXPECT_EQ(r.report["graph"]["frontiers"], 0);
}

// spec: EXPL-6
TEST(ExploreEndToEnd, optimisedMotionFliesCertifiedTrajectoriesAndReportsThem) {
  explore::RunConfig cfg = explore::defaultRunConfig();
  cfg.sim.max_sim_time_s = 300;
  cfg.explorer.local_motion = planner::LocalMotion::Optimised;
  const Outcome r = runIn(sim::makeBuiltinWorld("corridor", 1).value(), cfg);
  EXPECT_TRUE(r.rec.finished);
  EXPECT_EQ(r.rec.collisions, 0u);
  const auto& tr = r.report["trajectory"];
  EXPECT_EQ(tr["local_motion"], "optimised");
  EXPECT_GT(tr["local_plans"].get<int>(), 0);
  // Within the certificate's own rounding allowance (LOCAL-4: relative 1e-9; braking sits exactly on a_max).
  EXPECT_LE(tr["certified"]["max_speed"].get<double>(), cfg.vehicle.v_max * (1 + 1e-9));
  EXPECT_LE(tr["certified"]["max_acc"].get<double>(), cfg.vehicle.a_max * (1 + 1e-9));
  EXPECT_GE(tr["certified"]["min_clearance_m"].get<double>(), cfg.vehicle.radius);
  EXPECT_GT(r.report["memory_bytes"]["local_grid"].get<double>(), 0.0);
  // What the simulator measured on the flown positions (finite differences every physics step, clearance from
  // the ground truth), independent of the certificates above.
  std::printf("flown: max speed %.4f m/s, max acc %.4f m/s2, min clearance %.4f m, coverage %.4f\n", r.rec.max_speed,
              r.rec.max_acc, r.rec.min_clearance_m, r.rec.coverage);
  EXPECT_LE(r.rec.max_speed, cfg.vehicle.v_max * (1 + 1e-6));
  EXPECT_LE(r.rec.max_acc, cfg.vehicle.a_max * (1 + 1e-6));
  EXPECT_GE(r.rec.min_clearance_m, cfg.vehicle.radius);
  EXPECT_GT(r.rec.max_speed, 0.5 * cfg.vehicle.v_max);  // it flies, not creeps
  EXPECT_GE(r.rec.coverage, 0.9);                       // 0.96 measured at seed 1
}

// spec: EXPL-4
TEST(ExploreEndToEnd, theSegmentFollowerStaysSelectable) {
  explore::RunConfig cfg = explore::defaultRunConfig();
  cfg.sim.max_sim_time_s = 300;
  ASSERT_EQ(cfg.explorer.local_motion, planner::LocalMotion::Optimised);  // the default (issue 5)
  cfg.explorer.local_motion = planner::LocalMotion::Follower;
  const Outcome r = runIn(sim::makeBuiltinWorld("corridor", 1).value(), cfg);
  EXPECT_TRUE(r.rec.finished);
  EXPECT_EQ(r.rec.collisions, 0u);
  EXPECT_EQ(r.report["trajectory"]["local_motion"], "follower");
  EXPECT_GE(r.rec.coverage, 0.9);
}

// spec: EXPL-2
TEST(ExploreEndToEnd, aFrontierInsideAWallIsReplacedByNodeCorrection) {
  // The first frame does not see the block ahead: a frontier is placed inside it. Node correction visits it
  // where the vehicle stops (the default) or removes it (the paper's rule); either way the room is explored.
  for (const bool visits : {true, false}) {
    explore::RunConfig cfg = explore::defaultRunConfig();
    cfg.sim.max_sim_time_s = 400;
    cfg.explorer.correction_visits = visits;
    const Outcome r = runIn(roomWithBlock(), cfg, 1);
    EXPECT_GE(visits ? r.stats.correction_visits : r.stats.removed_by_correction, 1u);
    EXPECT_EQ(visits ? r.stats.removed_by_correction : r.stats.correction_visits, 0u);
    EXPECT_EQ(r.rec.collisions, 0u);
    EXPECT_TRUE(r.rec.finished);
    EXPECT_GE(r.rec.coverage, 0.9);
  }
}

// spec: EXPL-1
TEST(ExploreEndToEnd, sameWorldConfigAndSeedGiveTheSameReport) {
  explore::RunConfig cfg = explore::defaultRunConfig();
  cfg.sim.max_sim_time_s = 120;
  const sim::World w = sim::makeBuiltinWorld("corridor", 1).value();
  Outcome a = runIn(w, cfg), b = runIn(w, cfg);
  a.report.erase("timing_ms");
  b.report.erase("timing_ms");
  EXPECT_EQ(a.report.dump(), b.report.dump());
  EXPECT_EQ(a.rec.flown, b.rec.flown);
  cfg.setSeed(2);
  Outcome c = runIn(w, cfg);
  c.report.erase("timing_ms");
  EXPECT_NE(a.report.dump(), c.report.dump());  // another seed: other noise, another run
}

// spec: EXPL-5
TEST(ExploreEndToEnd, badFramesAreRefused) {
  planner::Explorer ex =
      planner::Explorer::create(planner::ExplorerConfig{}, planner::VehicleLimits{}, harness::steadySeconds).value();
  Frame f;
  f.stamp_s = 1.0;
  f.T_W_B.translation() = Vec3(NAN, 0, 0);
  EXPECT_EQ(ex.step(f).error().where, "frame.T_W_B");
  f.T_W_B = Eigen::Isometry3d::Identity();
  f.T_W_B.linear() *= 2.0;
  EXPECT_EQ(ex.step(f).error().where, "frame.T_W_B");
  f.T_W_B = Eigen::Isometry3d::Identity();
  EXPECT_TRUE(ex.step(f).ok());
  EXPECT_EQ(ex.step(f).error().where, "frame.stamp_s");  // not increasing
  f.stamp_s = NAN;
  EXPECT_EQ(ex.step(f).error().where, "frame.stamp_s");
  EXPECT_EQ(ex.stats().iterations, 1u);
}

// spec: EXPL-5
TEST(ExploreEndToEnd, aFrameOutsideTheFlightBoundsIsRefused) {
  planner::ExplorerConfig cfg;
  cfg.graph.bounds = Box{Vec3(-5, -5, -1), Vec3(5, 5, 2)};
  for (const auto motion : {planner::LocalMotion::Optimised, planner::LocalMotion::Follower}) {
    cfg.local_motion = motion;
    planner::Explorer ex = planner::Explorer::create(cfg, planner::VehicleLimits{}, harness::steadySeconds).value();
    Frame f;
    f.stamp_s = 1.0;
    f.T_W_B.translation() = Vec3(0, 5.2, 1);
    auto refused = ex.step(f);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().where, "frame.T_W_B");
    EXPECT_NE(refused.error().message.find("outside the flight bounds"), std::string::npos) << refused.error().message;
    EXPECT_EQ(ex.stats().iterations, 0u);
    f.T_W_B.translation() = Vec3(0, 5, 1);  // on a face: inside
    EXPECT_TRUE(ex.step(f).ok());
    f.stamp_s = 2.0;
    f.T_W_B.translation() = Vec3(0, 0, -1.5);
    EXPECT_EQ(ex.step(f).error().where, "frame.T_W_B");
    EXPECT_EQ(ex.stats().iterations, 1u);
  }
}

// spec: EXPL-3
TEST(ExploreEndToEnd, aTargetNeverReachedIsRemovedAfterMaxAttempts) {
  // The vehicle never moves (every frame comes from the start): each target's trajectory ends unreached,
  // each costs an attempt, and after max_attempts each is removed; the run then ends with no frontier.
  planner::ExplorerConfig cfg;
  planner::Explorer ex = planner::Explorer::create(cfg, planner::VehicleLimits{}, harness::steadySeconds).value();
  Frame f;
  for (int k = 0; k < 720; ++k) {
    const double a = k * std::numbers::pi / 360;
    if (a > 0.5 && a < 1.5) continue;  // an opening: frontiers there
    f.points_B.emplace_back(static_cast<float>(3 * std::cos(a)), static_cast<float>(3 * std::sin(a)), 0.0f);
  }
  bool finished = false;
  for (int k = 0; k < 20000 && !finished; ++k) {
    f.stamp_s = 0.1 * k;
    auto s = ex.step(f);
    ASSERT_TRUE(s.ok());
    finished = s.value().command.finished;
  }
  EXPECT_TRUE(finished);
  EXPECT_GE(ex.stats().unreachable_removed, 1u);
  EXPECT_EQ(ex.graph().frontierCount(), 0u);
  EXPECT_EQ(ex.stats().visits, 0u);
}

namespace {
struct GeneratedCase {
  const char* world;  // a generated world's name, with its seed
  planner::LocalMotion motion;
};

std::string caseName(const ::testing::TestParamInfo<GeneratedCase>& info) {
  std::string name = info.param.world;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name + (info.param.motion == planner::LocalMotion::Follower ? "_follower" : "_optimised");
}

class GeneratedWorlds : public ::testing::TestWithParam<GeneratedCase> {};
}  // namespace

// spec: EXPL-1 OPEN-3
// Worlds of each kind the frontier rules alone left "finished" at 25-88 % (rooms behind 0.8-1.2 m doors, maze
// branches seen past a corner), at seeds kept out of every tuning run: a run ends only with its world seen.
TEST_P(GeneratedWorlds, aFinishedRunHasSeenItsWorld) {
  const GeneratedCase& c = GetParam();
  explore::RunConfig cfg = explore::defaultRunConfig();
  cfg.sim.max_sim_time_s = 600;
  cfg.explorer.local_motion = c.motion;
  auto generated = sim::generateWorld(c.world, 1);
  ASSERT_TRUE(generated.ok()) << generated.error().describe();
  const Outcome r = runIn(generated.value().world, cfg);
  std::printf("%s: finished %d, coverage %.4f, %.1f s, %zu openings found, %zu frontiers made for them\n", c.world,
              r.rec.finished ? 1 : 0, r.rec.coverage, r.rec.sim_time_s, r.stats.openings_found, r.stats.reopened);
  EXPECT_TRUE(r.rec.finished);
  EXPECT_EQ(r.rec.collisions, 0u);
  // The issue's bar for generated worlds; 99 % is met by all but rooms 401 with the follower (98.6 %).
  if (r.rec.finished) {
    EXPECT_GE(r.rec.coverage, 0.98);
  }
}

INSTANTIATE_TEST_SUITE_P(
    HeldOut, GeneratedWorlds,
    ::testing::Values(GeneratedCase{"gen:rooms:seed=401,length=12", planner::LocalMotion::Optimised},
                      GeneratedCase{"gen:rooms:seed=401,length=12", planner::LocalMotion::Follower},
                      GeneratedCase{"gen:rooms:seed=402,length=12", planner::LocalMotion::Optimised},
                      GeneratedCase{"gen:rooms:seed=402,length=12", planner::LocalMotion::Follower},
                      GeneratedCase{"gen:maze:seed=401,cells_x=4,cells_y=4", planner::LocalMotion::Optimised},
                      GeneratedCase{"gen:maze:seed=401,cells_x=4,cells_y=4", planner::LocalMotion::Follower},
                      GeneratedCase{"gen:maze:seed=402,cells_x=4,cells_y=4", planner::LocalMotion::Optimised},
                      GeneratedCase{"gen:maze:seed=402,cells_x=4,cells_y=4", planner::LocalMotion::Follower},
                      GeneratedCase{"gen:office:seed=401,size_x=16", planner::LocalMotion::Optimised}),
    caseName);
