// rapidcheck properties: exact solvers against the brute-force oracle, heuristic against exact, open mode
// against the closed tour of the zeroed-return-column matrix.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "atsp_test_support.h"

namespace omnitopo::atsp {
namespace {

// spec: ATSP-6 ATSP-4
RC_GTEST_PROP(AtspProperties, heldKarpEqualsBruteForce, ()) {
  const CostMatrix c = *test::genMatrix(1, 9);
  const Mode mode = *test::genMode(c.size());
  const auto r = solveHeldKarp(c, mode);
  RC_ASSERT(r.ok());
  RC_ASSERT(r.value().cost == test::bruteForce(c, mode));
  RC_ASSERT(r.value().proven_optimal);
}

// spec: ATSP-7 ATSP-4
RC_GTEST_PROP(AtspProperties, branchAndBoundEqualsBruteForce, ()) {
  const CostMatrix c = *test::genMatrix(1, 9);
  const Mode mode = *test::genMode(c.size());
  Options o;
  o.seed = *rc::gen::arbitrary<std::uint64_t>();
  const auto r = solveBranchAndBound(c, mode, o);
  RC_ASSERT(r.ok());
  RC_ASSERT(r.value().cost == test::bruteForce(c, mode));
  RC_ASSERT(r.value().proven_optimal);
  RC_ASSERT(r.value().lower_bound == r.value().cost);
}

// spec: ATSP-4
RC_GTEST_PROP(AtspProperties, heuristicNeverBeatsExactAndBoundIsValid, ()) {
  const CostMatrix c = *test::genMatrix(1, 14);
  const Mode mode = *test::genMode(c.size());
  Options o;
  o.seed = *rc::gen::arbitrary<std::uint64_t>();
  const auto h = solveLocalSearch(c, mode, o);
  const auto e = solveHeldKarp(c, mode);
  RC_ASSERT(h.ok() && e.ok());
  RC_ASSERT(h.value().cost >= e.value().cost);
  RC_ASSERT(h.value().lower_bound <= e.value().cost);
  RC_ASSERT(!h.value().proven_optimal || h.value().cost == e.value().cost);
}

// spec: ATSP-5
RC_GTEST_PROP(AtspProperties, openPathEqualsClosedTourWithZeroedReturnColumn, ()) {
  const CostMatrix c = *test::genMatrix(1, 9);
  const std::size_t start = *rc::gen::inRange<std::size_t>(0, c.size());
  const auto open = solveHeldKarp(c, Mode::openFrom(start));
  const auto closed = solveHeldKarp(test::zeroReturnColumn(c, start), Mode::closed(start));
  RC_ASSERT(open.ok() && closed.ok());
  RC_ASSERT(open.value().cost == closed.value().cost);
  RC_ASSERT(open.value().cost == tourCost(c, Mode::openFrom(start), open.value().order));
  const auto bb = solveBranchAndBound(c, Mode::openFrom(start));
  RC_ASSERT(bb.ok());
  RC_ASSERT(bb.value().cost == closed.value().cost);
}

// spec: ATSP-7 ATSP-4
RC_GTEST_PROP(AtspProperties, branchAndBoundOnALimitReturnsTourAndValidBound, ()) {
  const CostMatrix c = *test::genMatrix(10, 13);
  const Mode mode = *test::genMode(c.size());
  Options o;
  o.node_limit = 1;
  o.max_kicks = 1;
  const auto r = solveBranchAndBound(c, mode, o);
  const auto e = solveHeldKarp(c, mode);
  RC_ASSERT(r.ok() && e.ok());
  RC_ASSERT(isValidOrder(c.size(), mode, r.value().order));
  RC_ASSERT(r.value().lower_bound <= e.value().cost);
  RC_ASSERT(r.value().cost >= e.value().cost);
  RC_ASSERT(r.value().proven_optimal == (r.value().cost == r.value().lower_bound));
}

}  // namespace
}  // namespace omnitopo::atsp
