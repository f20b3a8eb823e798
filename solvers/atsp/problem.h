#pragma once
// The ATSP problem (mode, options) and what a solver returns (order, cost, bound, guarantees).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "omnitopo/core/result.h"
#include "omnitopo/solvers/atsp/cost_matrix.h"

namespace omnitopo::atsp {

/// Closed tour (back to the start) or open path from the start with a free end.
enum class TourKind { Closed, OpenPath };

/// What is asked: the tour kind and the fixed start node (order[0] of every answer).
struct Mode {
  /// Closed tour or open path.
  TourKind kind = TourKind::Closed;
  std::size_t start = 0;  ///< node index; closed tours are rotated to begin here
  /// A closed tour, reported from `start`.
  static Mode closed(std::size_t start = 0) { return {TourKind::Closed, start}; }
  /// An open path from `start`, ending anywhere (the exploration case).
  static Mode openFrom(std::size_t start) { return {TourKind::OpenPath, start}; }
};

/// Limits and seed. Defaults give a deterministic run bounded by node/iteration counts only.
struct Options {
  /// Monotonic clock in seconds, injected by the caller; empty: no time limit is applied and time_s is 0.
  std::function<double()> now_s;
  /// Time budget in seconds, used only with now_s. Must be >= 0 (infinity: none).
  double time_limit_s = std::numeric_limits<double>::infinity();
  /// Branch-and-bound: most search nodes expanded before it stops with a gap. Must be >= 1.
  std::uint64_t node_limit = 200'000;
  /// Local search: kicks (double-bridge perturbations); 0 chooses from n, or with a time budget (now_s and
  /// a finite time_limit_s) restarts until the budget is spent (see local_search.h).
  std::uint64_t max_kicks = 0;
  /// Local search: stop as soon as a tour costs at most this (a known optimum, as LKH's OPTIMUM; benchmarks
  /// measure the time to reach it). Negative: no target.
  Cost target_cost = -1;
  /// Seed of the local search's generator: same input and seed give the same answer.
  std::uint64_t seed = 1;
  /// Held-Karp refuses tables bigger than this, before allocating (bytes).
  std::size_t memory_limit_bytes = std::size_t{64} << 20;
  /// solve(): Held-Karp up to this n (its time grows as 2^n n^2), branch-and-bound above.
  std::size_t held_karp_max_n = 12;

  /// Checks the fields; the error names the field.
  Status validate() const;
};

/// What a solver promises, as data (OMPL's PlannerSpecs).
struct Guarantees {
  bool exact = false;    ///< proves optimality when it completes within its limits
  bool anytime = false;  ///< stops on a time/node limit with its best tour and a bound
};

/// Why the solver stopped.
enum class StopReason { Completed, NodeLimit, TimeLimit, KickLimit };

/// A solver's answer. Invariants (ATSP-2..4) are checked by checkSolution().
struct Solution {
  std::vector<std::size_t> order;  ///< each node once, order[0] == mode.start
  Cost cost = 0;                   ///< tourCost(order); kUnreachable when it uses an unreachable arc
  bool proven_optimal = false;     ///< true only when no order has a lower cost
  Cost lower_bound = 0;            ///< no order costs less; kUnreachable: no finite order exists
  double time_s = 0.0;             ///< time used by the solver per options.now_s (0 without a clock)
  std::uint64_t nodes = 0;         ///< search nodes (B&B), DP layers (Held-Karp) or kicks (local search)
  /// Why it stopped; on a limit, order is the best found.
  StopReason stop = StopReason::Completed;
  std::string solver;     ///< which method produced it ("held-karp", "branch-and-bound", ...)
  Guarantees guarantees;  ///< what that method guarantees
};

/// Cost of visiting `order` under `mode` (closed: with the return arc); kUnreachable if any arc is missing.
/// Precondition: isValidOrder(n, mode, order).
Cost tourCost(const CostMatrix& c, const Mode& mode, const std::vector<std::size_t>& order);
/// True when `order` is a permutation of 0..n-1 beginning with mode.start.
bool isValidOrder(std::size_t n, const Mode& mode, const std::vector<std::size_t>& order);
/// (cost - lower_bound) / lower_bound in percent (0 when proven or lower_bound is 0 and cost is 0).
double gapPercent(const Solution& s);
/// Checks that mode.start < n: the error names the field.
Status validateMode(const CostMatrix& c, const Mode& mode);
/// Contracts every solver's answer satisfies: ATSP-2 (valid order), ATSP-3 (cost recomputes),
/// ATSP-4 (lower_bound <= cost; proven implies equality).
void checkSolution(const CostMatrix& c, const Mode& mode, const Solution& s);

}  // namespace omnitopo::atsp
