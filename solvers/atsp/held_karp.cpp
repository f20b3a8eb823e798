#include "omnitopo/solvers/atsp/held_karp.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "omnitopo/solvers/atsp/work_matrix.h"

namespace omnitopo::atsp {

std::size_t heldKarpBytes(std::size_t n) {
  if (n <= 1) return 0;
  const std::size_t m = n - 1;
  if (m > 40) return std::numeric_limits<std::size_t>::max();
  const std::size_t cells = (std::size_t{1} << m);
  const std::size_t limit = std::numeric_limits<std::size_t>::max() / sizeof(Cost) / m;
  if (cells > limit) return std::numeric_limits<std::size_t>::max();
  return cells * m * sizeof(Cost);
}

Guarantees heldKarpGuarantees() { return {.exact = true, .anytime = false}; }

namespace {

/// The subset DP with cells of type T over the m = n - 1 nodes other than the start (bit k of a mask is
/// others[k]). dp[mask * m + j] is the cheapest path start -> (all of mask) ending at others[j], and kInf
/// for j outside mask, so a cell is the dense minimum over k of dp[prev * m + k] + into[j * m + k]: no
/// branch on membership, and masks in increasing order read only smaller masks. Returns the optimal cycle
/// from the start and its work cost in *best.
template <class T>
std::vector<std::size_t> heldKarpCycle(const detail::WorkMatrix& w, std::size_t start, T inf, Cost* best) {
  std::vector<std::size_t> others;
  for (std::size_t v = 0; v < w.n; ++v)
    if (v != start) others.push_back(v);
  const std::size_t m = others.size();
  std::vector<T> into(m * m), from_start(m), to_start(m);  // into[j * m + k] = w(others[k], others[j])
  for (std::size_t j = 0; j < m; ++j) {
    from_start[j] = static_cast<T>(w(start, others[j]));
    to_start[j] = static_cast<T>(w(others[j], start));
    for (std::size_t k = 0; k < m; ++k) into[j * m + k] = k == j ? inf : static_cast<T>(w(others[k], others[j]));
  }
  const std::size_t full = (std::size_t{1} << m) - 1;
  std::vector<T> dp((full + 1) * m, inf);
  for (std::size_t mask = 1; mask <= full; ++mask) {
    T* row = &dp[mask * m];
    for (std::size_t bits = mask; bits != 0; bits &= bits - 1) {
      const auto j = static_cast<std::size_t>(std::countr_zero(bits));
      const std::size_t prev = mask & ~(std::size_t{1} << j);
      if (prev == 0) {
        row[j] = from_start[j];
        continue;
      }
      const T* from = &dp[prev * m];
      const T* in_j = &into[j * m];
      T cell = inf;
      for (std::size_t k = 0; k < m; ++k) cell = std::min<T>(cell, static_cast<T>(from[k] + in_j[k]));
      row[j] = cell;
    }
  }
  std::size_t last = 0;
  T total = inf;
  for (std::size_t j = 0; j < m; ++j) {
    const T t = static_cast<T>(dp[full * m + j] + to_start[j]);
    if (t < total) {
      total = t;
      last = j;
    }
  }
  *best = static_cast<Cost>(total);
  // Walk back: a predecessor k with dp[mask \ j][k] + w(k, j) == dp[mask][j].
  std::vector<std::size_t> rev{others[last]};
  std::size_t mask = full;
  std::size_t j = last;
  while (mask != (std::size_t{1} << j)) {
    const std::size_t prev = mask & ~(std::size_t{1} << j);
    std::size_t pick = m;
    for (std::size_t k = 0; k < m && pick == m; ++k)
      if ((prev >> k & 1U) && dp[prev * m + k] + into[j * m + k] == dp[mask * m + j]) pick = k;
    OMNITOPO_INVARIANT("ATSP-6", pick < m);
    rev.push_back(others[pick]);
    mask = prev;
    j = pick;
  }
  std::vector<std::size_t> cycle{start};
  cycle.insert(cycle.end(), rev.rbegin(), rev.rend());
  return cycle;
}

}  // namespace

Result<Solution> solveHeldKarp(const CostMatrix& c, const Mode& mode, const Options& options) {
  if (auto s = validateMode(c, mode); !s) return s.error();
  if (auto s = options.validate(); !s) return s.error();
  const std::size_t n = c.size();
  const std::size_t bytes = heldKarpBytes(n);
  if (bytes > options.memory_limit_bytes)
    return Error{
        "Held-Karp needs " +
            (bytes == std::numeric_limits<std::size_t>::max() ? std::string("more than 2^64") : std::to_string(bytes)) +
            " bytes for n = " + std::to_string(n) + ", above memory_limit_bytes = " +
            std::to_string(options.memory_limit_bytes) + "; use branch-and-bound or local search",
        "held-karp"};
  OMNITOPO_EXPECTS("ATSP-6", bytes <= options.memory_limit_bytes);
  const double t0 = detail::clockNow(options);
  const detail::WorkMatrix w = detail::makeWorkMatrix(c, mode);
  std::vector<std::size_t> cycle{mode.start};
  Cost best = 0;
  if (n > 1) {
    // int32 cells when no path (n arcs) reaches inf = 2^29, so inf + inf still fits: half the table, twice
    // the lanes (the frontier case). int64 otherwise: paths stay below n * (kMaxNodes kMaxArcCost + 1) << 2^61.
    const Cost largest = *std::max_element(w.w.begin(), w.w.end());
    constexpr Cost kInf32 = Cost{1} << 29;
    if (largest < kInf32 / static_cast<Cost>(n))
      cycle = heldKarpCycle<std::int32_t>(w, mode.start, static_cast<std::int32_t>(kInf32), &best);
    else
      cycle = heldKarpCycle<Cost>(w, mode.start, Cost{1} << 61, &best);
  }
  Solution s = detail::finishSolution(c, mode, w, std::move(cycle), best);
  s.solver = "held-karp";
  s.guarantees = heldKarpGuarantees();
  s.nodes = n - 1;
  s.time_s = detail::elapsed(options, t0);
  OMNITOPO_ENSURES("ATSP-6", s.proven_optimal);
  return s;
}

}  // namespace omnitopo::atsp
