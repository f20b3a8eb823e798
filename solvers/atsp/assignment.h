#pragma once
// Internal: the linear assignment problem (Hungarian method, shortest augmenting paths with potentials) on
// the work matrix with forbidden arcs. Its value is a lower bound on every tour avoiding those arcs; it can
// be re-solved incrementally (one augmentation, O(n^2)) after one assigned arc is forbidden.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "omnitopo/solvers/atsp/work_matrix.h"

namespace omnitopo::atsp::detail {

struct Assignment {
  std::vector<Cost> u, v;       ///< row and column potentials: w(i,j) - u[i] - v[j] >= 0 on allowed arcs
  std::vector<int> col_of_row;  ///< assigned column of each row, -1 if none
  std::vector<int> row_of_col;  ///< assigned row of each column, -1 if none
  Cost value = 0;               ///< sum of w over the assigned arcs
};

/// Solves from scratch; forbidden[i*n+j] != 0 bars arc i->j (the diagonal must be forbidden).
/// Returns false when no complete assignment avoids the forbidden arcs.
bool solveAssignment(const WorkMatrix& w, const std::vector<std::uint8_t>& forbidden, Assignment& a);

/// After row `row` was unassigned (one free row, one free column), restores a complete optimal assignment
/// with one augmenting path. Returns false when none exists (then `a` is unusable).
bool augmentRow(const WorkMatrix& w, const std::vector<std::uint8_t>& forbidden, Assignment& a, int row);

/// Recomputes a.value from the assignment.
void updateValue(const WorkMatrix& w, Assignment& a);

}  // namespace omnitopo::atsp::detail
