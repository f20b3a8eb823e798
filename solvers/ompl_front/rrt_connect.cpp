#include "omnitopo/solvers/ompl_front/rrt_connect.h"

#include <cmath>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

namespace omnitopo::ompl_front {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// A uniform sampler with its own seed, so that a search does not depend on OMPL's process-wide seed.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

Vec3 toVec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1], r->values[2]};
}

}  // namespace

Status RrtConfig::validate() const {
  if (seed == 0) return Error{"must be > 0 (OMPL refuses seed 0)", "rrt.seed"};
  if (max_iterations < 1) return Error{"must be at least 1", "rrt.max_iterations"};
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(max_time_s)) return Error{"must be finite and positive", "rrt.max_time_s"};
  if (!positive(range_m)) return Error{"must be finite and positive", "rrt.range_m"};
  if (!positive(check_resolution_m)) return Error{"must be finite and positive", "rrt.check_resolution_m"};
  return Ok{};
}

bool segmentValid(const Vec3& a, const Vec3& b, const std::function<bool(const Vec3&)>& valid, double resolution) {
  const int steps = static_cast<int>(std::ceil((b - a).norm() / resolution));
  for (int i = 0; i <= steps; ++i)
    if (!valid(steps == 0 ? a : Vec3(a + (b - a) * (static_cast<double>(i) / steps)))) return false;
  return true;
}

Result<std::vector<Vec3>> findPath(const Vec3& start, const Vec3& goal, const Eigen::AlignedBox3d& bounds,
                                   const std::function<bool(const Vec3&)>& valid, const RrtConfig& cfg) {
  OMNITOPO_EXPECTS("LOCAL-3", cfg.validate().ok() && !bounds.isEmpty());
  if (!bounds.contains(start) || !valid(start)) return Error{"start is not valid", "rrt.start"};
  if (!bounds.contains(goal) || !valid(goal)) return Error{"goal is not valid", "rrt.goal"};
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // OMPL's console is process-wide; keep it quiet here.
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  for (int d = 0; d < 3; ++d) {
    b.setLow(d, bounds.min()[d]);
    b.setHigh(d, bounds.max()[d]);
  }
  space->setBounds(b);
  const std::uint32_t seed = cfg.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  space->setLongestValidSegmentFraction(cfg.check_resolution_m / space->getMaximumExtent());
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&valid](const ob::State* s) { return valid(toVec(s)); });
  si->setup();
  ob::ScopedState<ob::RealVectorStateSpace> from(space), to(space);
  for (int d = 0; d < 3; ++d) {
    from[d] = start[d];
    to[d] = goal[d];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(from, to);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setRange(cfg.range_m);
  planner->setProblemDefinition(pdef);
  planner->setup();
  // RRT-Connect asks the condition once per iteration: counting the asks bounds the iterations.
  int asked = 0;
  const ob::PlannerTerminationCondition iterations([&asked, &cfg] { return ++asked > cfg.max_iterations; });
  const ob::PlannerStatus status = planner->solve(
      ob::plannerOrTerminationCondition(iterations, ob::timedPlannerTerminationCondition(cfg.max_time_s)));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return Error{"no path found within the limits", "rrt"};
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Vec3> raw;
  for (const ob::State* s : path->getStates()) raw.push_back(toVec(s));
  // Greedy shortcut: from each kept point jump to the farthest later point in plain sight.
  std::vector<Vec3> out{raw.front()};
  for (std::size_t i = 0; i + 1 < raw.size();) {
    std::size_t j = raw.size() - 1;
    while (j > i + 1 && !segmentValid(raw[i], raw[j], valid, cfg.check_resolution_m)) --j;
    // OMPL checked its own edges at its own sample points; ours must hold at ours too.
    if (j == i + 1 && !segmentValid(raw[i], raw[j], valid, cfg.check_resolution_m))
      return Error{"an RRT edge fails the check at the check resolution", "rrt"};
    out.push_back(raw[j]);
    i = j;
  }
  OMNITOPO_ENSURES("LOCAL-3", (out.front() - start).norm() < 1e-9 && (out.back() - goal).norm() < 1e-9);
  return out;
}

}  // namespace omnitopo::ompl_front
