#pragma once
// LKH-style local search for the asymmetric case: a Lin-Kernighan chain of reversal-free segment
// insertions (depth 1 is the 3-opt move a -> b, d -> a+, b- -> d+, Or-opt its short-segment case; depth 2
// a sequential 5-opt move, tried from the three best open first steps), plus 2-opt with reversal priced in
// O(1) by prefix sums, driven by candidate lists of the cheapest arcs each way and don't-look bits, and
// iterated with local double-bridge kicks (A B C D -> A D C B) from a seeded greedy start, in a walk that
// keeps tours costing no more than its own, kicks harder while it stalls and restarts from a new greedy tour
// when that fails too. Seeded and deterministic: kick counts, never the clock, decide where it stops.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "omnitopo/solvers/atsp/problem.h"

namespace omnitopo::atsp {

/// Local search's guarantees: heuristic, anytime (a time/kick limit returns its best tour).
Guarantees localSearchGuarantees();

/// Most kicks when options.max_kicks == 0: 8n for n <= 12, 20n above (ATSP-9).
std::uint64_t defaultKicks(std::size_t n);
/// With options.max_kicks == 0 the search also stops after this many kicks in a row without a better tour:
/// max(120, n) (ATSP-9).
std::uint64_t stallKicks(std::size_t n);

/// Best order found by iterated local search. lower_bound is the assignment bound; proven_optimal only
/// when the tour meets it. Stops early on options.time_limit_s (with a clock) or after the kicks.
Result<Solution> solveLocalSearch(const CostMatrix& c, const Mode& mode, const Options& options = {});

namespace detail {
struct WorkMatrix;
/// The iterated local search on a work matrix: returns a cycle (node order), its work cost in *cost and
/// the kicks used in *kicks; stops as soon as the cost reaches `lower_bound`.
std::vector<std::size_t> iteratedLocalSearch(const WorkMatrix& w, const Options& options, double t0, Cost lower_bound,
                                             Cost* cost, std::uint64_t* kicks, StopReason* stop);
}  // namespace detail

}  // namespace omnitopo::atsp
