// The local search's own moves (ATSP-8): the LK chain, 2-opt with reversal and the kicks keep a tour whose
// tracked cost is its real cost. Checked builds also verify it after every single move (the contract).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "atsp_test_support.h"
#include "solvers/atsp/assignment.h"
#include "solvers/atsp/work_matrix.h"

namespace omnitopo::atsp {
namespace {

/// Runs the iterated local search on (c, mode) the way solveLocalSearch does; returns the cycle and
/// checks that it is a permutation whose work cost is the reported one.
void checkSearch(const CostMatrix& c, const Mode& mode, std::uint64_t seed, std::uint64_t kicks) {
  const detail::WorkMatrix w = detail::makeWorkMatrix(c, mode);
  std::vector<std::uint8_t> forbidden(w.n * w.n, 0);
  for (std::size_t i = 0; i < w.n; ++i) forbidden[i * w.n + i] = 1;
  detail::Assignment ap;
  Cost lb = 0;
  if (w.n > 1 && detail::solveAssignment(w, forbidden, ap)) lb = ap.value;
  Options o;
  o.seed = seed;
  o.max_kicks = kicks;
  Cost cost = -1;
  std::uint64_t used = 0;
  StopReason stop = StopReason::Completed;
  const std::vector<std::size_t> cycle = detail::iteratedLocalSearch(w, o, 0.0, lb, &cost, &used, &stop);
  RC_ASSERT(cycle.size() == w.n);
  std::vector<std::size_t> sorted = cycle;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) RC_ASSERT(sorted[k] == k);
  RC_ASSERT(w.cycleCost(cycle) == cost);
  RC_ASSERT(cost >= lb);
  RC_ASSERT(used <= kicks);
}

// spec: ATSP-8
RC_GTEST_PROP(AtspLocalSearch, movesKeepATourAndItsTrackedCostOnCornerMatrices, ()) {
  const CostMatrix c = *test::genMatrix(1, 30);
  const Mode mode = *test::genMode(c.size());
  checkSearch(c, mode, *rc::gen::arbitrary<std::uint64_t>(), *rc::gen::inRange<std::uint64_t>(1, 200));
}

// spec: ATSP-8
RC_GTEST_PROP(AtspLocalSearch, movesKeepATourAndItsTrackedCostOnSpreadCosts, ()) {
  // Distinct-ish costs make long improving chains and reversals common (the corner mix is mostly ties).
  const std::size_t n = *rc::gen::inRange<std::size_t>(4, 60);
  const auto v = *rc::gen::container<std::vector<Cost>>(n * n, rc::gen::inRange<Cost>(0, 100000));
  const CostMatrix c = CostMatrix::fromRowMajor(n, v).value();
  const Mode mode = *test::genMode(n);
  checkSearch(c, mode, *rc::gen::arbitrary<std::uint64_t>(), *rc::gen::inRange<std::uint64_t>(1, 300));
}

// spec: ATSP-8 ATSP-4
RC_GTEST_PROP(AtspLocalSearch, nearSymmetricCostsExerciseReversalsAndStayAboveExact, ()) {
  // c(i,j) = |x_i - x_j| + small asymmetric noise: the kro124p kind, where 2-opt with reversal fires.
  const std::size_t n = *rc::gen::inRange<std::size_t>(4, 13);
  const auto x = *rc::gen::container<std::vector<Cost>>(n, rc::gen::inRange<Cost>(0, 1000));
  const auto noise = *rc::gen::container<std::vector<Cost>>(n * n, rc::gen::inRange<Cost>(0, 20));
  std::vector<Cost> v(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) v[i * n + j] = std::abs(x[i] - x[j]) + noise[i * n + j];
  const CostMatrix c = CostMatrix::fromRowMajor(n, v).value();
  const Mode mode = *test::genMode(n);
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  checkSearch(c, mode, seed, 100);
  Options o;
  o.seed = seed;
  const auto h = solveLocalSearch(c, mode, o);
  const auto e = solveHeldKarp(c, mode);
  RC_ASSERT(h.ok() && e.ok());
  RC_ASSERT(h.value().cost >= e.value().cost);
}

}  // namespace
}  // namespace omnitopo::atsp
