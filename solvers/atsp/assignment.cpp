#include "omnitopo/solvers/atsp/assignment.h"

#include <limits>

namespace omnitopo::atsp::detail {

namespace {
constexpr Cost kInf = std::numeric_limits<Cost>::max() / 4;
}

bool augmentRow(const WorkMatrix& w, const std::vector<std::uint8_t>& forbidden, Assignment& a, int row) {
  const int n = static_cast<int>(w.n);
  // Dijkstra over reduced costs from the free row; the root is a virtual column holding `row`.
  std::vector<Cost> minv(w.n, kInf);
  std::vector<int> way(w.n, -1);  // previous column on the shortest path (-1: the root)
  std::vector<char> used(w.n, 0);
  int cur_row = row;
  int cur_col = -1;
  int j1 = -1;
  while (true) {
    Cost delta = kInf;
    j1 = -1;
    const std::size_t base = static_cast<std::size_t>(cur_row) * w.n;
    for (int j = 0; j < n; ++j) {
      if (used[j]) continue;
      if (!forbidden[base + j]) {
        const Cost rc = w.w[base + j] - a.u[cur_row] - a.v[j];
        if (rc < minv[j]) {
          minv[j] = rc;
          way[j] = cur_col;
        }
      }
      if (minv[j] < delta && minv[j] < kInf / 2) {  // kInf minus deltas is still "unreached"
        delta = minv[j];
        j1 = j;
      }
    }
    if (j1 < 0) return false;  // no allowed arc leads to a free column
    a.u[row] += delta;
    for (int j = 0; j < n; ++j) {
      if (used[j]) {
        a.u[a.row_of_col[j]] += delta;
        a.v[j] -= delta;
      } else {
        minv[j] -= delta;
      }
    }
    used[j1] = 1;
    cur_col = j1;
    cur_row = a.row_of_col[j1];
    if (cur_row < 0) break;
  }
  for (int j = j1; j >= 0;) {
    const int prev = way[j];
    const int r = prev < 0 ? row : a.row_of_col[prev];
    a.row_of_col[j] = r;
    a.col_of_row[r] = j;
    j = prev;
  }
  return true;
}

void updateValue(const WorkMatrix& w, Assignment& a) {
  a.value = 0;
  for (std::size_t i = 0; i < w.n; ++i) a.value += w(i, static_cast<std::size_t>(a.col_of_row[i]));
}

bool solveAssignment(const WorkMatrix& w, const std::vector<std::uint8_t>& forbidden, Assignment& a) {
  a.u.assign(w.n, 0);
  a.v.assign(w.n, 0);
  a.col_of_row.assign(w.n, -1);
  a.row_of_col.assign(w.n, -1);
  for (std::size_t i = 0; i < w.n; ++i)
    if (!augmentRow(w, forbidden, a, static_cast<int>(i))) return false;
  updateValue(w, a);
  return true;
}

}  // namespace omnitopo::atsp::detail
