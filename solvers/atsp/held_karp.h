#pragma once
// Held-Karp dynamic programming over subsets: exact, O(2^n n^2) time, O(2^n n) memory.

#include <cstddef>

#include "omnitopo/solvers/atsp/problem.h"

namespace omnitopo::atsp {

/// Bytes of the Held-Karp table for n nodes (2^(n-1) * (n-1) costs); SIZE_MAX when it cannot be indexed.
std::size_t heldKarpBytes(std::size_t n);

/// Held-Karp's guarantees: exact, not anytime.
Guarantees heldKarpGuarantees();

/// Optimal order by Held-Karp. Error (before any allocation, ATSP-6) when the table exceeds
/// options.memory_limit_bytes, or on a bad mode/options. Ignores time and node limits.
Result<Solution> solveHeldKarp(const CostMatrix& c, const Mode& mode, const Options& options = {});

}  // namespace omnitopo::atsp
