#include "solvers/atsp/held_karp.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "solvers/atsp/work_matrix.h"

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

  // others[k]: the k-th node that is not the start; subsets are masks over k.
  std::vector<std::size_t> others;
  for (std::size_t v = 0; v < n; ++v)
    if (v != mode.start) others.push_back(v);
  const std::size_t m = others.size();
  std::vector<std::size_t> cycle{mode.start};
  Cost best = 0;
  if (m > 0) {
    constexpr Cost kInf = std::numeric_limits<Cost>::max();
    const std::size_t full = (std::size_t{1} << m) - 1;
    // dp[mask * m + j]: cheapest path start -> (all of mask) ending at others[j], j in mask.
    std::vector<Cost> dp((full + 1) * m, kInf);
    for (std::size_t j = 0; j < m; ++j) dp[(std::size_t{1} << j) * m + j] = w(mode.start, others[j]);
    for (std::size_t mask = 1; mask <= full; ++mask) {
      for (std::size_t j = 0; j < m; ++j) {
        const Cost here = dp[mask * m + j];
        if (here == kInf || !(mask >> j & 1U)) continue;
        const std::size_t row = others[j] * n;
        for (std::size_t k = 0; k < m; ++k) {
          if (mask >> k & 1U) continue;
          const std::size_t next = (mask | std::size_t{1} << k) * m + k;
          const Cost cand = here + w.w[row + others[k]];
          if (cand < dp[next]) dp[next] = cand;
        }
      }
    }
    std::size_t last = 0;
    best = kInf;
    for (std::size_t j = 0; j < m; ++j) {
      const Cost total = dp[full * m + j] + w(others[j], mode.start);
      if (total < best) {
        best = total;
        last = j;
      }
    }
    // Walk back: a predecessor k with dp[mask \ j][k] + w(k, j) == dp[mask][j].
    std::vector<std::size_t> rev{others[last]};
    std::size_t mask = full;
    std::size_t j = last;
    while (mask != (std::size_t{1} << j)) {
      const std::size_t prev_mask = mask & ~(std::size_t{1} << j);
      std::size_t pick = m;
      for (std::size_t k = 0; k < m && pick == m; ++k)
        if ((prev_mask >> k & 1U) && dp[prev_mask * m + k] != kInf &&
            dp[prev_mask * m + k] + w(others[k], others[j]) == dp[mask * m + j])
          pick = k;
      OMNITOPO_INVARIANT("ATSP-6", pick < m);
      rev.push_back(others[pick]);
      mask = prev_mask;
      j = pick;
    }
    cycle.insert(cycle.end(), rev.rbegin(), rev.rend());
  }
  Solution s = detail::finishSolution(c, mode, w, std::move(cycle), best);
  s.solver = "held-karp";
  s.guarantees = heldKarpGuarantees();
  s.nodes = m;
  s.time_s = detail::elapsed(options, t0);
  OMNITOPO_ENSURES("ATSP-6", s.proven_optimal);
  return s;
}

}  // namespace omnitopo::atsp
