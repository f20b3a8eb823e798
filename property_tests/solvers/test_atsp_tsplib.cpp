// The TSPLIB instances in data/tsplib: exact proofs and heuristic quality.
#include <gtest/gtest.h>

#include <string>

#include "omnitopo/app/tsplib/tsplib.h"
#include "omnitopo/solvers/atsp/solve.h"

namespace omnitopo::atsp {
namespace {

CostMatrix loadInstance(const std::string& name) {
  auto inst = tsplib::load(std::string(OMNITOPO_DATA_DIR) + "/tsplib/" + name + ".atsp");
  EXPECT_TRUE(inst.ok()) << (inst.ok() ? "" : inst.error().describe());
  return std::move(inst).value().matrix;
}

struct Known {
  const char* name;
  Cost optimum;
};

// spec: ATSP-6 ATSP-7
TEST(AtspTsplib, exactProvesThePublishedOptima) {
  for (const Known k : {Known{"br17", 39}, Known{"ftv33", 1286}, Known{"ftv38", 1530}, Known{"ftv47", 1776}}) {
    const auto r = solveExact(loadInstance(k.name), Mode::closed(0));
    ASSERT_TRUE(r.ok()) << k.name << ": " << r.error().describe();
    EXPECT_TRUE(r.value().proven_optimal) << k.name;
    EXPECT_EQ(r.value().cost, k.optimum) << k.name;
    EXPECT_EQ(r.value().lower_bound, k.optimum) << k.name;
  }
}

// spec: ATSP-7
TEST(AtspTsplib, branchAndBoundStoppedByNodeLimitReportsAGap) {
  const auto r = solveBranchAndBound(loadInstance("ft53"), Mode::closed(0), [] {
    Options o;
    o.node_limit = 50;
    return o;
  }());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().stop, StopReason::NodeLimit);
  EXPECT_FALSE(r.value().proven_optimal);
  EXPECT_LE(r.value().lower_bound, 6905);
  EXPECT_GE(r.value().cost, 6905);
  EXPECT_GT(gapPercent(r.value()), 0.0);
}

constexpr Known kAll[] = {{"br17", 39},   {"ftv33", 1286}, {"ftv38", 1530}, {"ftv47", 1776},
                          {"ft53", 6905}, {"ftv55", 1608}, {"ftv64", 1839}, {"kro124p", 36230}};

Solution heuristic(const CostMatrix& c, std::uint64_t seed) {
  Options o;
  o.seed = seed;
  auto r = solveLocalSearch(c, Mode::closed(0), o);
  EXPECT_TRUE(r.ok());
  return std::move(r).value();
}

// spec: ATSP-4
TEST(AtspTsplib, heuristicStaysWithinOnePercentOnEverySeed) {
  for (const Known k : kAll) {
    const CostMatrix c = loadInstance(k.name);
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Solution s = heuristic(c, seed);
      EXPECT_GE(s.cost, k.optimum) << k.name;
      EXPECT_LE(static_cast<double>(s.cost), 1.01 * static_cast<double>(k.optimum)) << k.name << " seed " << seed;
      EXPECT_LE(s.lower_bound, k.optimum) << k.name;
    }
  }
}

// spec: ATSP-4 ATSP-9
TEST(AtspTsplib, heuristicReachesThePublishedOptimumOnFourOfFiveSeeds) {
  for (const Known k : kAll) {
    const CostMatrix c = loadInstance(k.name);
    int hits = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) hits += heuristic(c, seed).cost == k.optimum ? 1 : 0;
    EXPECT_GE(hits, 4) << k.name;
  }
}

// spec: ATSP-9 ATSP-4
TEST(AtspTsplib, restartsFindTheOptimumWithinAFixedKickBudget) {
  // 1000 kicks reach the optimum on every seed of these; the same walk without restarts (only harder kicks
  // while it stalls) missed on p43 5 of 10 seeds, ftv38 2, ftv64 1 (seen).
  for (const Known k : {Known{"p43", 5620}, Known{"ftv38", 1530}, Known{"ftv64", 1839}}) {
    const CostMatrix c = loadInstance(k.name);
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      Options o;
      o.seed = seed;
      o.max_kicks = 1000;
      EXPECT_EQ(solveLocalSearch(c, Mode::closed(0), o).value().cost, k.optimum) << k.name << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace omnitopo::atsp
