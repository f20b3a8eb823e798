// The generated instance families (solvers/atsp/families.h), and the local search judged against the exact
// solver on a fixed corpus of them: instances nobody tuned on, whose optima are proven here.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <memory>

#include "omnitopo/solvers/atsp/families.h"
#include "omnitopo/solvers/atsp/solve.h"

namespace omnitopo::atsp {
namespace {

RC_GTEST_PROP(AtspFamilies, theSameSeedGivesTheSameMatrixAndTheCostsAreValid, ()) {
  const Family f = *rc::gen::elementOf(allFamilies());
  const std::size_t n = *rc::gen::inRange<std::size_t>(1, 40);
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  const CostMatrix a = generateInstance(f, n, seed), b = generateInstance(f, n, seed);
  RC_ASSERT(a.size() == n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      RC_ASSERT(a(i, j) == b(i, j));
      RC_ASSERT(i == j || (a(i, j) >= 0 && a(i, j) < kMaxArcCost));
    }
}

RC_GTEST_PROP(AtspFamilies, roadCostsAreShortestRoutes, ()) {
  // Floyd-Warshall closed them: no detour through a third node is cheaper (up to the rounding of each).
  const std::size_t n = *rc::gen::inRange<std::size_t>(2, 30);
  const CostMatrix c = generateInstance(Family::Road, n, *rc::gen::arbitrary<std::uint64_t>());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < n; ++k)
        if (i != j && k != i && k != j) RC_ASSERT(c(i, j) <= c(i, k) + c(k, j) + 1);
}

RC_GTEST_PROP(AtspFamilies, nearSymmetricCostsDifferByAtMostFivePercentEachWay, ()) {
  const std::size_t n = *rc::gen::inRange<std::size_t>(2, 30);
  const CostMatrix c = generateInstance(Family::NearSymmetric, n, *rc::gen::arbitrary<std::uint64_t>());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j)
      RC_ASSERT(static_cast<double>(std::max(c(i, j), c(j, i))) <=
                1.05 * static_cast<double>(std::min(c(i, j), c(j, i))) + 1.0);
}

TEST(AtspFamilies, differentSeedsAndFamiliesGiveDifferentMatrices) {
  const CostMatrix a = generateInstance(Family::Uniform, 12, 1);
  const CostMatrix b = generateInstance(Family::Uniform, 12, 2);
  const CostMatrix r = generateInstance(Family::Road, 12, 1);
  int same_seed = 0, same_family = 0;
  for (std::size_t i = 0; i < 12; ++i)
    for (std::size_t j = 0; j < 12; ++j) {
      same_seed += a(i, j) == b(i, j) ? 1 : 0;
      same_family += a(i, j) == r(i, j) ? 1 : 0;
    }
  EXPECT_LT(same_seed, 20);
  EXPECT_LT(same_family, 20);
}

struct Corpus {
  Family family;
  std::size_t n;
};

// Sizes where the exact solver proves the optimum in well under a second even in checked builds. A search that
// stops after a tenth of its stall budget misses 10 of 56 (seeds 1-8; seen). Uniform costs at n = 60 are
// beyond it (1-2 % above the optimum on two of four seeds): bench_atsp reports them.
constexpr Corpus kCorpus[] = {
    {Family::Uniform, 40}, {Family::Uniform, 50}, {Family::NearSymmetric, 16}, {Family::Road, 18}, {Family::Road, 24}};

// spec: ATSP-4 ATSP-9
TEST(AtspFamilies, localSearchReachesTheProvenOptimumOnEveryCorpusInstance) {
  for (const Corpus& k : kCorpus)
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const CostMatrix c = generateInstance(k.family, k.n, seed);
      const auto e = solveExact(c, Mode::closed(0));
      ASSERT_TRUE(e.ok() && e.value().proven_optimal) << familyName(k.family) << " n " << k.n << " seed " << seed;
      Options o;
      o.seed = seed;
      const auto h = solveLocalSearch(c, Mode::closed(0), o);
      ASSERT_TRUE(h.ok());
      EXPECT_EQ(h.value().cost, e.value().cost) << familyName(k.family) << " n " << k.n << " seed " << seed;
    }
}

/// A clock that advances one microsecond per reading: a time budget of T seconds is about T * 1e6 readings,
/// so the test is deterministic and asserts nothing about real time.
struct FakeClock {
  double t = 0.0;
  double operator()() { return t += 1e-6; }
};

// spec: ATSP-9
RC_GTEST_PROP(AtspFamilies, withATimeBudgetOnlyTheClockTheBoundOrTheTargetStopTheSearch, ()) {
  const std::size_t n = *rc::gen::inRange<std::size_t>(11, 30);
  const CostMatrix c = generateInstance(*rc::gen::elementOf(allFamilies()), n, *rc::gen::arbitrary<std::uint64_t>());
  auto clock = std::make_shared<FakeClock>();
  Options o;
  o.seed = *rc::gen::arbitrary<std::uint64_t>();
  o.now_s = [clock] { return (*clock)(); };
  // Twice the readings the stall rule would allow without a budget: a search that still stopped on it fails.
  o.time_limit_s = 2e-6 * static_cast<double>(stallKicks(n));
  const auto r = solveLocalSearch(c, Mode::closed(0), o);
  RC_ASSERT(r.ok());
  RC_ASSERT(r.value().stop != StopReason::KickLimit);
  if (r.value().stop == StopReason::TimeLimit) RC_ASSERT(r.value().nodes >= stallKicks(n));
}

// spec: ATSP-9
TEST(AtspFamilies, theTargetCostStopsTheSearchAsSoonAsATourMeetsIt) {
  const CostMatrix c = generateInstance(Family::Road, 24, 7);
  const auto e = solveExact(c, Mode::closed(0));
  ASSERT_TRUE(e.ok() && e.value().proven_optimal);
  Options o;
  o.max_kicks = 100000;
  o.target_cost = e.value().cost;
  const auto h = solveLocalSearch(c, Mode::closed(0), o);
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(h.value().cost, e.value().cost);
  EXPECT_LT(h.value().nodes, 100000U);       // stopped at the target, not on the kick limit
  o.target_cost = e.value().cost + 1000000;  // any tour meets it: no kick at all
  EXPECT_EQ(solveLocalSearch(c, Mode::closed(0), o).value().nodes, 0U);
}

}  // namespace
}  // namespace omnitopo::atsp
