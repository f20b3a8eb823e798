#pragma once
// The entry point the planner calls, and the list of every solver (for the conformance suite and tools).

#include <functional>
#include <string_view>
#include <vector>

#include "omnitopo/solvers/atsp/branch_and_bound.h"
#include "omnitopo/solvers/atsp/held_karp.h"
#include "omnitopo/solvers/atsp/local_search.h"
#include "omnitopo/solvers/atsp/problem.h"

namespace omnitopo::atsp {

/// Dispatcher: Held-Karp when n <= options.held_karp_max_n and its table fits the memory limit (exact,
/// microseconds for n <= 10), otherwise branch-and-bound warm-started by the local search, within the
/// node and time limits (proven when it completes, best tour and gap otherwise).
Result<Solution> solve(const CostMatrix& c, const Mode& mode, const Options& options = {});

/// Exact solver choice for tools: Held-Karp while its table fits options.memory_limit_bytes and n <= 17,
/// branch-and-bound above.
Result<Solution> solveExact(const CostMatrix& c, const Mode& mode, const Options& options = {});

/// Guarantees of solve(): exact when it completes, anytime.
Guarantees dispatcherGuarantees();

/// A solver as data: its name, what it guarantees, and how to call it.
struct SolverInfo {
  std::string_view name;  ///< "held-karp", "branch-and-bound", "local-search", "exact" or "auto"
  Guarantees guarantees;  ///< what its answers promise
  /// The solver; Error when the mode or options are invalid (or, for Held-Karp, the table exceeds the memory
  /// limit).
  std::function<Result<Solution>(const CostMatrix&, const Mode&, const Options&)> solve;
  std::size_t max_n;  ///< largest n it is meant for with default options (Held-Karp's table)
};

/// Every solver: held-karp, branch-and-bound, local-search, exact, auto.
std::vector<SolverInfo> allSolvers();

}  // namespace omnitopo::atsp
