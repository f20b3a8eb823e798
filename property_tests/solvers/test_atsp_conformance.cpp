// One conformance suite, run against every ATSP solver in allSolvers().
#include <gtest/gtest.h>

#include <cstdint>
#include <ostream>
#include <string>

#include "atsp_test_support.h"

namespace omnitopo::atsp {
namespace {

/// Deterministic instance stream for the suite (the rapidcheck properties cover shrinking).
struct Lcg {
  std::uint64_t s;
  std::uint64_t next() { return s = s * 6364136223846793005ULL + 1442695040888963407ULL; }
  std::uint64_t below(std::uint64_t b) { return (next() >> 33) % b; }
};

CostMatrix randomMatrix(Lcg& g, std::size_t n) {
  std::vector<Cost> v(n * n);
  for (Cost& c : v) {
    const auto kind = g.below(10);
    c = kind < 4   ? static_cast<Cost>(g.below(5))
        : kind < 8 ? static_cast<Cost>(g.below(1000))
        : kind < 9 ? kMaxArcCost - static_cast<Cost>(g.below(10))
                   : kUnreachable;
  }
  return CostMatrix::fromRowMajor(n, std::move(v)).value();
}

}  // namespace

/// Names the solver in gtest's output instead of dumping its bytes.
inline void PrintTo(const SolverInfo& s, std::ostream* os) { *os << s.name; }

namespace {

class Conformance : public ::testing::TestWithParam<SolverInfo> {};

// spec: ATSP-2 ATSP-3 ATSP-4
TEST_P(Conformance, validOrderStartCostAndHonestProof) {
  const SolverInfo& solver = GetParam();
  Lcg g{12345};
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + g.below(9);
    const CostMatrix c = randomMatrix(g, n);
    const std::size_t start = g.below(n);
    const Mode mode = g.below(2) ? Mode::openFrom(start) : Mode::closed(start);
    Options o;
    o.seed = g.next();
    const auto r = solver.solve(c, mode, o);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    const Solution& s = r.value();
    SCOPED_TRACE(std::string(solver.name) + " trial " + std::to_string(trial) + " n " + std::to_string(n));
    ASSERT_TRUE(isValidOrder(n, mode, s.order));
    EXPECT_EQ(s.order.front(), start);
    EXPECT_EQ(s.cost, tourCost(c, mode, s.order));
    const Cost opt = test::bruteForce(c, mode);
    EXPECT_GE(s.cost, opt);
    EXPECT_LE(s.lower_bound, opt);
    if (s.proven_optimal) {
      EXPECT_EQ(s.cost, opt);
    }
    if (solver.guarantees.exact && s.stop == StopReason::Completed) {
      EXPECT_TRUE(s.proven_optimal);
    }
    EXPECT_EQ(s.guarantees.exact, solver.guarantees.exact);
  }
}

// spec: ATSP-2
TEST_P(Conformance, sameInputAndSeedGiveSameAnswer) {
  const SolverInfo& solver = GetParam();
  Lcg g{777};
  for (int trial = 0; trial < 30; ++trial) {
    const std::size_t n = 2 + g.below(15);
    const CostMatrix c = randomMatrix(g, n);
    const Mode mode = Mode::openFrom(g.below(n));
    Options o;
    o.seed = 42;
    const auto a = solver.solve(c, mode, o);
    const auto b = solver.solve(c, mode, o);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a.value().order, b.value().order);
    EXPECT_EQ(a.value().cost, b.value().cost);
    EXPECT_EQ(a.value().lower_bound, b.value().lower_bound);
  }
}

// spec: ATSP-1
TEST_P(Conformance, badModeAndOptionsAreErrorsNotCrashes) {
  const SolverInfo& solver = GetParam();
  const CostMatrix c = CostMatrix::fromRows({{0, 1}, {1, 0}}).value();
  const auto bad_start = solver.solve(c, Mode::openFrom(2), Options{});
  ASSERT_FALSE(bad_start.ok());
  EXPECT_EQ(bad_start.error().where, "mode.start");
  Options o;
  o.time_limit_s = -1.0;
  const auto bad_time = solver.solve(c, Mode::closed(), o);
  ASSERT_FALSE(bad_time.ok());
  EXPECT_EQ(bad_time.error().where, "time_limit_s");
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, Conformance, ::testing::ValuesIn(allSolvers()),
                         [](const ::testing::TestParamInfo<SolverInfo>& param_info) {
                           std::string name(param_info.param.name);
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace omnitopo::atsp
