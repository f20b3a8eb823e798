#include "omnitopo/solvers/atsp/solve.h"

namespace omnitopo::atsp {

Guarantees dispatcherGuarantees() { return {.exact = true, .anytime = true}; }

Result<Solution> solve(const CostMatrix& c, const Mode& mode, const Options& options) {
  if (auto s = options.validate(); !s) return s.error();
  if (c.size() <= options.held_karp_max_n && heldKarpBytes(c.size()) <= options.memory_limit_bytes) {
    auto r = solveHeldKarp(c, mode, options);
    if (r) r.value().solver = "auto/held-karp";
    return r;
  }
  auto r = solveBranchAndBound(c, mode, options);
  if (r) r.value().solver = "auto/branch-and-bound";
  return r;
}

Result<Solution> solveExact(const CostMatrix& c, const Mode& mode, const Options& options) {
  if (c.size() <= 17 && heldKarpBytes(c.size()) <= options.memory_limit_bytes) return solveHeldKarp(c, mode, options);
  return solveBranchAndBound(c, mode, options);
}

std::vector<SolverInfo> allSolvers() {
  return {
      {"held-karp", heldKarpGuarantees(), solveHeldKarp, 17},
      {"branch-and-bound", branchAndBoundGuarantees(), solveBranchAndBound, kMaxNodes},
      {"local-search", localSearchGuarantees(), solveLocalSearch, kMaxNodes},
      {"exact", dispatcherGuarantees(), solveExact, kMaxNodes},
      {"auto", dispatcherGuarantees(), solve, kMaxNodes},
  };
}

}  // namespace omnitopo::atsp
