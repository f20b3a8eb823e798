#pragma once
// Internal: the matrix every solver actually minimises over. Unreachable arcs cost `big`, larger than any
// sum of n finite arcs, so minimising it minimises (number of unreachable arcs, finite cost)
// lexicographically without overflow; open mode zeroes the column of the start (ATSP-5).

#include <cstddef>
#include <vector>

#include "omnitopo/solvers/atsp/problem.h"

namespace omnitopo::atsp::detail {

struct WorkMatrix {
  std::size_t n = 0;
  std::size_t start = 0;
  Cost big = 1;         ///< cost of an unreachable arc; > n * (largest finite arc)
  std::vector<Cost> w;  ///< n*n row-major, diagonal 0 (never used)
  Cost operator()(std::size_t i, std::size_t j) const { return w[i * n + j]; }
  /// Sum of w along the closed cycle order[0] -> ... -> order[n-1] -> order[0].
  Cost cycleCost(const std::vector<std::size_t>& order) const;
};

/// Builds the work matrix of (c, mode). Precondition: validateMode(c, mode) is ok.
WorkMatrix makeWorkMatrix(const CostMatrix& c, const Mode& mode);

/// Turns a work-matrix cycle and bound into a Solution in the caller's terms (rotated to the start, cost
/// recomputed on c, bound translated) and checks it (ATSP-2..5).
Solution finishSolution(const CostMatrix& c, const Mode& mode, const WorkMatrix& w, std::vector<std::size_t> cycle,
                        Cost work_lower_bound);

/// Time elapsed since `t0` per the injected clock (0 without one).
double elapsed(const Options& o, double t0);
/// The injected clock's reading, or 0.
double clockNow(const Options& o);
/// True when a clock is injected and the budget since t0 is used up.
bool outOfTime(const Options& o, double t0);
/// True when a clock is injected and the time budget is finite.
bool hasTimeBudget(const Options& o);

}  // namespace omnitopo::atsp::detail
