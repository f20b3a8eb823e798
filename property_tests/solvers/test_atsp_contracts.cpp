// Matrix validation (ATSP-1) and the contracts themselves (death tests under the abort policy).
#include <gtest/gtest.h>

#include "omnitopo/solvers/atsp/solve.h"

namespace omnitopo::atsp {
namespace {

// spec: ATSP-1
TEST(AtspMatrix, rejectsBadInputWithTheCell) {
  EXPECT_EQ(CostMatrix::fromRows({}).error().where, "n");
  EXPECT_EQ(CostMatrix::fromRows({{0, 1}, {1}}).error().where, "row 1");
  EXPECT_EQ(CostMatrix::fromRows({{0, -3}, {1, 0}}).error().where, "c(0,1)");
  EXPECT_EQ(CostMatrix::fromRows({{0, 1}, {kMaxArcCost + 1, 0}}).error().where, "c(1,0)");
  const auto ok = CostMatrix::fromRows({{99999, kUnreachable}, {5, -7}});  // diagonal ignored
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok.value()(0, 0), 0);
  EXPECT_FALSE(ok.value().reachable(0, 1));
}

#ifndef OMNITOPO_CONTRACTS_REPORT
// spec: ATSP-1
TEST(AtspMatrixDeathTest, outOfRangeAccessIsAContractViolation) {
  const CostMatrix c = CostMatrix::fromRows({{0, 1}, {1, 0}}).value();
  EXPECT_DEATH((void)c(2, 0), "ATSP-1");
}

// spec: ATSP-2
TEST(AtspContractsDeathTest, tourCostOfAnInvalidOrderIsAContractViolation) {
  const CostMatrix c = CostMatrix::fromRows({{0, 1}, {1, 0}}).value();
  EXPECT_DEATH((void)tourCost(c, Mode::closed(0), {0, 0}), "ATSP-2");
}

// spec: ATSP-4
TEST(AtspContractsDeathTest, aSolutionClaimingAFalseBoundIsAContractViolation) {
  const CostMatrix c = CostMatrix::fromRows({{0, 1}, {1, 0}}).value();
  Solution s;
  s.order = {0, 1};
  s.cost = 2;
  s.lower_bound = 3;
  EXPECT_DEATH(checkSolution(c, Mode::closed(0), s), "ATSP-4");
}
#endif

// spec: ATSP-6
TEST(AtspHeldKarp, refusesTablesAboveTheMemoryLimitBeforeAllocating) {
  std::vector<Cost> v(25 * 25, 1);
  const CostMatrix c = CostMatrix::fromRowMajor(25, v).value();
  EXPECT_EQ(heldKarpBytes(25), (std::size_t{1} << 24) * 24 * sizeof(Cost));
  const auto r = solveHeldKarp(c, Mode::closed(0), [] {
    Options o;
    o.memory_limit_bytes = 1 << 20;
    return o;
  }());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "held-karp");
  EXPECT_NE(r.error().message.find("memory_limit_bytes"), std::string::npos);
  EXPECT_EQ(heldKarpBytes(200), std::numeric_limits<std::size_t>::max());
}

// spec: ATSP-3
TEST(AtspUnreachable, noFiniteTourIsReportedAsUnreachableNeverOverflowed) {
  const CostMatrix c = CostMatrix::fromRows({{0, kUnreachable, 1}, {kUnreachable, 0, kUnreachable}, {1, 1, 0}}).value();
  for (const auto& solver : allSolvers()) {
    const auto r = solver.solve(c, Mode::closed(0), Options{});
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.value().cost, kUnreachable) << solver.name;  // node 1 has no way out to a finite tour
  }
  const auto open = solveHeldKarp(c, Mode::openFrom(0));
  ASSERT_TRUE(open.ok());
  EXPECT_EQ(open.value().cost, 2);  // 0 -> 2 -> 1 exists as an open path
}

}  // namespace
}  // namespace omnitopo::atsp
