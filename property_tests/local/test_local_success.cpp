// The local planner's success rate in open scenes: soundness properties (test_local_planner.cpp) pass a planner
// that always falls back to a stop; this one does not. Deterministic scenes (seeds 1-80): a goal 1.5-2.5 m away
// in level flight, up to four spheres none of which comes within 0.7 m of the straight way to it, so a
// certified trajectory to the goal always exists. A success is an optimised, certified trajectory (no fallback)
// that ends within 0.2 m of the goal; the rate must be at least 95% for each backend.

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "omnitopo/planner/local/local_planner.h"
#include "scenes.h"

using namespace omnitopo;
using namespace omnitopo::planner;

namespace {

double fakeClock() { return 0.0; }

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

struct OpenScene {
  std::vector<Vec3> points_W;
  Vec3 goal;
};

OpenScene openScene(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OpenScene s;
  const double bearing = 2 * M_PI * u(rng);
  s.goal = (1.5 + u(rng)) * Vec3(std::cos(bearing), std::sin(bearing), 0.0);
  const int spheres = static_cast<int>(u(rng) * 5.0);
  for (int placed = 0, tries = 0; placed < spheres && tries < 100; ++tries) {
    const double r = 0.2 + 0.3 * u(rng);
    const Vec3 c(-3.0 + 6.0 * u(rng), -3.0 + 6.0 * u(rng), -0.6 + 1.2 * u(rng));
    if (distanceToSegment(c, Vec3::Zero(), s.goal) < r + 0.7) continue;
    scene::addSphere(s.points_W, c, r);
    ++placed;
  }
  return s;
}

void successRateAtLeast95(trajopt::Backend backend, const char* name) {
  LocalPlannerConfig cfg;
  cfg.backend = backend;
  int successes = 0, fallbacks = 0, short_of_goal = 0;
  const int scenes = 80;
  for (unsigned seed = 1; seed <= scenes; ++seed) {
    LocalPlanner lp = LocalPlanner::create(cfg, VehicleLimits{}, &fakeClock).value();
    const OpenScene sc = openScene(seed);
    const auto r = lp.plan(scene::frameAt(Vec3::Zero(), sc.points_W), VehicleState{}, {Vec3::Zero(), sc.goal}, true);
    ASSERT_TRUE(r.ok()) << "seed " << seed << ": " << r.error().describe();
    const LocalPlan& plan = r.value();
    const double miss = (plan.trajectory.position(plan.trajectory.endTime()) - sc.goal).norm();
    if (plan.stats.failed || !plan.certificate.ok)
      ++fallbacks;
    else if (miss > 0.2)
      ++short_of_goal;
    else
      ++successes;
  }
  std::printf("local planner (%s) in open scenes: %d / %d succeeded, %d fell back, %d ended short of the goal\n", name,
              successes, scenes, fallbacks, short_of_goal);
  EXPECT_GE(successes * 100, 95 * scenes) << fallbacks << " fell back, " << short_of_goal << " ended short";
}

}  // namespace

// spec: LOCAL-6
TEST(LocalPlannerSuccess, nloptSucceedsInOpenScenes) { successRateAtLeast95(trajopt::Backend::NLopt, "nlopt"); }

// spec: LOCAL-6
TEST(LocalPlannerSuccess, ipoptSucceedsInOpenScenes) { successRateAtLeast95(trajopt::Backend::Ipopt, "ipopt"); }
