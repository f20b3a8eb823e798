#pragma once
// LKH-style local search for the asymmetric case: a Lin-Kernighan chain of reversal-free segment
// insertions (depth 1 is the 3-opt move a -> b, d -> a+, b- -> d+, Or-opt its short-segment case; deeper
// steps chain them into sequential 2k+1-opt moves), plus 2-opt with reversal priced in O(1) by prefix sums,
// driven by candidate lists of the cheapest arcs each way and don't-look bits, and iterated with local
// double-bridge kicks (A B C D -> A D C B) from a seeded greedy start, in a walk that keeps tours costing no
// more than its own, kicks harder while it stalls and restarts from a new greedy tour when that fails too.
// The walks alternate between the matrix with a shallow chain (5-opt, breadth 3) and its transpose with a
// deep one (13-opt, breadth 1). Seeded: without a time budget kick counts decide where it stops, so the
// answer depends on the seed alone; with one it restarts until the budget is spent.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "omnitopo/solvers/atsp/problem.h"

namespace omnitopo::atsp {

/// Local search's guarantees: heuristic, anytime (a time/kick limit returns its best tour).
Guarantees localSearchGuarantees();

/// Most kicks when options.max_kicks == 0 and no time budget: 8n for n <= 12, 50n above (ATSP-9).
std::uint64_t defaultKicks(std::size_t n);
/// With options.max_kicks == 0 and no time budget the search also stops after this many kicks in a row
/// without a better tour: max(360, 3n) (ATSP-9).
std::uint64_t stallKicks(std::size_t n);

/// Largest n whose lower bound is Held-Karp's optimum rather than the assignment bound (10).
std::size_t exactBoundMaxN();

/// Best order found by iterated local search. lower_bound is the assignment bound (Held-Karp's optimum up to
/// exactBoundMaxN() nodes); proven_optimal only when the tour meets it. Stops at the bound, at
/// options.target_cost, on options.time_limit_s (with a clock), or after the kicks (ATSP-9).
Result<Solution> solveLocalSearch(const CostMatrix& c, const Mode& mode, const Options& options = {});

namespace detail {
struct WorkMatrix;
/// The iterated local search on a work matrix: returns a cycle (node order), its work cost in *cost and
/// the kicks used in *kicks; stops as soon as the cost reaches `lower_bound` or options.target_cost.
std::vector<std::size_t> iteratedLocalSearch(const WorkMatrix& w, const Options& options, double t0, Cost lower_bound,
                                             Cost* cost, std::uint64_t* kicks, StopReason* stop);
}  // namespace detail

}  // namespace omnitopo::atsp
