#pragma once
// LKH-style local search for the asymmetric case, without segment reversal: sequential 3-opt "segment
// insertion" moves (a -> b, d -> a+, b- -> d+; Or-opt is the short-segment case) driven by candidate
// lists ranked by assignment reduced costs (the ATSP analogue of LKH's alpha-nearness), don't-look bits,
// and iterated with random segment-swap (double-bridge) kicks. Seeded and deterministic.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "solvers/atsp/problem.h"

namespace omnitopo::atsp {

/// Local search's guarantees: heuristic, anytime (a time/kick limit returns its best tour).
Guarantees localSearchGuarantees();

/// Kicks used when options.max_kicks == 0: 4n for n <= 12 (the sub-0.1 ms frontier case), 3000 above.
std::uint64_t defaultKicks(std::size_t n);

/// Best order found by iterated local search. lower_bound is the assignment bound; proven_optimal only
/// when the tour meets it. Stops early on options.time_limit_s (with a clock) or after the kicks.
Result<Solution> solveLocalSearch(const CostMatrix& c, const Mode& mode, const Options& options = {});

namespace detail {
struct WorkMatrix;
/// The iterated local search on a work matrix: returns a cycle (node order), its work cost in *cost and
/// the kicks used in *kicks. u, v: assignment potentials for candidate ranking (may be empty);
/// stops as soon as the cost reaches `lower_bound`.
std::vector<std::size_t> iteratedLocalSearch(const WorkMatrix& w, const Options& options, double t0,
                                             const std::vector<Cost>& u, const std::vector<Cost>& v,
                                             Cost lower_bound, Cost* cost, std::uint64_t* kicks,
                                             StopReason* stop);
}  // namespace detail

}  // namespace omnitopo::atsp
