#pragma once
// Branch-and-bound with the assignment-problem bound and subtour-elimination branching (Carpaneto,
// Dell'Amico and Toth): each node's assignment is re-solved from its parent's with one O(n^2)
// augmentation; the incumbent starts from the local search.

#include "omnitopo/solvers/atsp/problem.h"

namespace omnitopo::atsp {

/// Branch-and-bound's guarantees: exact when it completes, anytime (a limit returns best tour and bound).
Guarantees branchAndBoundGuarantees();

/// Optimal order, proven, unless options.node_limit or the time budget stops it first: then the best order
/// found with lower_bound = the least bound among the unexplored nodes (proven_optimal false).
Result<Solution> solveBranchAndBound(const CostMatrix& c, const Mode& mode, const Options& options = {});

}  // namespace omnitopo::atsp
