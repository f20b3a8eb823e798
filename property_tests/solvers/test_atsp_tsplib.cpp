// The TSPLIB instances in ../shared/tsplib: exact proofs and heuristic quality.
#include <gtest/gtest.h>

#include <string>

#include "harness/tsplib/tsplib.h"
#include "solvers/atsp/solve.h"

namespace omnitopo::atsp {
namespace {

CostMatrix loadShared(const std::string& name) {
  auto inst = tsplib::load(std::string(OMNITOPO_SHARED_DIR) + "/tsplib/" + name + ".atsp");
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
    const auto r = solveExact(loadShared(k.name), Mode::closed(0));
    ASSERT_TRUE(r.ok()) << k.name << ": " << r.error().describe();
    EXPECT_TRUE(r.value().proven_optimal) << k.name;
    EXPECT_EQ(r.value().cost, k.optimum) << k.name;
    EXPECT_EQ(r.value().lower_bound, k.optimum) << k.name;
  }
}

// spec: ATSP-7
TEST(AtspTsplib, branchAndBoundStoppedByNodeLimitReportsAGap) {
  const auto r = solveBranchAndBound(loadShared("ft53"), Mode::closed(0), [] {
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

// spec: ATSP-4
TEST(AtspTsplib, heuristicStaysWithinOnePercentOnEverySeed) {
  for (const Known k : {Known{"br17", 39}, Known{"ftv33", 1286}, Known{"ftv38", 1530}, Known{"ftv47", 1776},
                        Known{"ft53", 6905}, Known{"ftv55", 1608}, Known{"ftv64", 1839}, Known{"kro124p", 36230}}) {
    const CostMatrix c = loadShared(k.name);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const auto r = solveLocalSearch(c, Mode::closed(0), [seed] {
        Options o;
        o.seed = seed;
        return o;
      }());
      ASSERT_TRUE(r.ok());
      EXPECT_GE(r.value().cost, k.optimum) << k.name;
      EXPECT_LE(static_cast<double>(r.value().cost), 1.01 * static_cast<double>(k.optimum))
          << k.name << " seed " << seed;
      EXPECT_LE(r.value().lower_bound, k.optimum) << k.name;
    }
  }
}

}  // namespace
}  // namespace omnitopo::atsp
