// The local search's own moves (ATSP-8): the LK chain, 2-opt with reversal and the kicks keep a tour whose
// tracked cost is its real cost. Checked builds also verify it after every single move (the contract).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "atsp_test_support.h"
#include "omnitopo/solvers/atsp/assignment.h"
#include "omnitopo/solvers/atsp/initial_tour.h"
#include "omnitopo/solvers/atsp/work_matrix.h"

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

// spec: ATSP-8 ATSP-9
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

// spec: ATSP-8
RC_GTEST_PROP(AtspLocalSearch, greedyStartsVisitEveryNodeOnceAndDependOnlyOnTheSeed, ()) {
  const CostMatrix c = *test::genMatrix(1, 40);
  const detail::WorkMatrix w = detail::makeWorkMatrix(c, *test::genMode(c.size()));
  const int n = static_cast<int>(w.n);
  // Any arc subset: too few arcs leave many paths to chain, all of them a complete cycle.
  std::vector<detail::Arc> arcs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && *rc::gen::inRange(0, 4) == 0) arcs.push_back({i, j});
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  const int noise = *rc::gen::inRange(0, 200);
  detail::Rng r1(seed), r2(seed);
  const std::vector<int> a = detail::greedyCycle(w, arcs, r1, noise);
  const std::vector<int> b = detail::greedyCycle(w, arcs, r2, noise);
  RC_ASSERT(a == b);
  std::vector<int> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  RC_ASSERT(static_cast<int>(sorted.size()) == n);
  for (int k = 0; k < n; ++k) RC_ASSERT(sorted[k] == k);
}

// spec: ATSP-8
TEST(AtspLocalSearch, greedyStartTakesTheCheapestArcsWhenThereIsNoNoise) {
  // Costs 1 on the cycle 0 -> 2 -> 1 -> 3 -> 0, 5 elsewhere: greedy over every arc without noise finds it.
  std::vector<Cost> v(16, 5);
  for (auto [i, j] : {std::pair{0, 2}, {2, 1}, {1, 3}, {3, 0}}) v[i * 4 + j] = 1;
  const CostMatrix c = CostMatrix::fromRowMajor(4, v).value();
  const detail::WorkMatrix w = detail::makeWorkMatrix(c, Mode::closed(0));
  std::vector<detail::Arc> arcs;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (i != j) arcs.push_back({i, j});
  detail::Rng rng(7);
  EXPECT_EQ(detail::greedyCycle(w, arcs, rng, 0), (std::vector<int>{0, 2, 1, 3}));
}

// spec: ATSP-9
RC_GTEST_PROP(AtspLocalSearch, defaultBudgetStopsAtTheCapOrAfterAStall, ()) {
  const std::size_t n = *rc::gen::inRange<std::size_t>(4, 40);
  const auto v = *rc::gen::container<std::vector<Cost>>(n * n, rc::gen::inRange<Cost>(0, 100000));
  const CostMatrix c = CostMatrix::fromRowMajor(n, v).value();
  Options o;
  o.seed = *rc::gen::arbitrary<std::uint64_t>();
  const auto r = solveLocalSearch(c, *test::genMode(n), o);
  RC_ASSERT(r.ok());
  const std::uint64_t used = r.value().nodes;
  RC_ASSERT(used <= defaultKicks(n));
  // Stopped on kicks before the cap: only the stall rule does that, and it needs stallKicks(n) kicks at least.
  if (r.value().stop == StopReason::KickLimit && used < defaultKicks(n)) RC_ASSERT(used >= stallKicks(n));
}

}  // namespace
}  // namespace omnitopo::atsp
