#include "omnitopo/solvers/atsp/branch_and_bound.h"

#include <algorithm>
#include <limits>

#include "omnitopo/solvers/atsp/assignment.h"
#include "omnitopo/solvers/atsp/local_search.h"
#include "omnitopo/solvers/atsp/work_matrix.h"

namespace omnitopo::atsp {

namespace {

struct Node {
  std::vector<std::uint8_t> forbidden;  // n*n: 1 = arc excluded (diagonal always)
  std::vector<int> fixed_succ;          // included arc i -> fixed_succ[i], or -1
  detail::Assignment ap;
};

/// The cycles of an assignment, each as its node sequence.
std::vector<std::vector<int>> cyclesOf(const std::vector<int>& succ) {
  std::vector<std::vector<int>> cycles;
  std::vector<char> seen(succ.size(), 0);
  for (std::size_t s = 0; s < succ.size(); ++s) {
    if (seen[s]) continue;
    std::vector<int> cyc;
    for (int v = static_cast<int>(s); !seen[v]; v = succ[v]) {
      seen[v] = 1;
      cyc.push_back(v);
    }
    cycles.push_back(std::move(cyc));
  }
  return cycles;
}

}  // namespace

Guarantees branchAndBoundGuarantees() { return {.exact = true, .anytime = true}; }

Result<Solution> solveBranchAndBound(const CostMatrix& c, const Mode& mode, const Options& options) {
  if (auto s = validateMode(c, mode); !s) return s.error();
  if (auto s = options.validate(); !s) return s.error();
  const double t0 = detail::clockNow(options);
  const detail::WorkMatrix w = detail::makeWorkMatrix(c, mode);
  const std::size_t n = w.n;

  Node root;
  root.forbidden.assign(n * n, 0);
  for (std::size_t i = 0; i < n; ++i) root.forbidden[i * n + i] = 1;
  root.fixed_succ.assign(n, -1);
  const bool root_ok = n > 1 && detail::solveAssignment(w, root.forbidden, root.ap);
  const Cost root_lb = root_ok ? root.ap.value : 0;

  // Incumbent from the local search (its own limits are the kicks; it shares the time budget).
  Cost best_cost = 0;
  std::uint64_t kicks = 0;
  StopReason ls_stop = StopReason::Completed;
  // A short warm start (n kicks unless set; 10n took the whole 50 ms budget at n = 100): the search proves the rest,
  // and the planner's n = 20-30 case should not pay the full heuristic budget first. n, not 2n, since the walk starts
  // from a greedy tour and kicks harder when it stalls: solve() on bench_atsp's random open paths (5 instances) took
  // 16 / 85 / 286 Mi instructions at n = 20 / 50 / 100 with the old 2n-kick walk, 18 / 97 / 388 with 2n of the new
  // one, 11 / 53 / 261 with n; TSPLIB proofs: ftv33 -15%, ftv38 +17%, ftv47, ftv55 and ftv64 within 1%.
  Options warm = options;
  if (warm.max_kicks == 0) warm.max_kicks = static_cast<std::uint64_t>(n);
  std::vector<std::size_t> best = detail::iteratedLocalSearch(w, warm, t0, root_lb, &best_cost, &kicks, &ls_stop);

  std::vector<Node> stack;
  std::vector<Cost> stack_lb;
  if (root_ok && root_lb < best_cost) {
    stack.push_back(std::move(root));
    stack_lb.push_back(root_lb);
  }
  std::uint64_t nodes = 0;
  StopReason stop = StopReason::Completed;
  std::vector<int> succ(n);
  while (!stack.empty()) {
    if (nodes >= options.node_limit) {
      stop = StopReason::NodeLimit;
      break;
    }
    if ((nodes & 15U) == 0 && detail::outOfTime(options, t0)) {
      stop = StopReason::TimeLimit;
      break;
    }
    Node node = std::move(stack.back());
    const Cost lb = stack_lb.back();
    stack.pop_back();
    stack_lb.pop_back();
    if (lb >= best_cost) continue;
    ++nodes;
    const std::vector<std::vector<int>> cycles = cyclesOf(node.ap.col_of_row);
    if (cycles.size() == 1) {
      best_cost = lb;
      best.assign(cycles[0].begin(), cycles[0].end());
      continue;
    }
    // Branch on the subtour with the fewest free arcs: child h excludes its h-th free arc and includes
    // the free arcs before it, so the children partition the tours that break this subtour.
    std::size_t pick = 0, pick_free = std::numeric_limits<std::size_t>::max();
    for (std::size_t k = 0; k < cycles.size(); ++k) {
      std::size_t free = 0;
      for (int v : cycles[k]) free += node.fixed_succ[v] < 0 ? 1 : 0;
      if (free < pick_free) {
        pick_free = free;
        pick = k;
      }
    }
    std::vector<Node> children;
    std::vector<Cost> child_lb;
    std::vector<int> included;
    for (int from : cycles[pick]) {
      const int to = node.ap.col_of_row[from];
      if (node.fixed_succ[from] >= 0) continue;
      Node child{node.forbidden, node.fixed_succ, node.ap};
      child.forbidden[static_cast<std::size_t>(from) * n + to] = 1;
      for (int i : included) {
        const int j = child.fixed_succ[i] = node.ap.col_of_row[i];
        for (std::size_t k = 0; k < n; ++k) {
          if (static_cast<int>(k) != j) child.forbidden[static_cast<std::size_t>(i) * n + k] = 1;
          if (static_cast<int>(k) != i) child.forbidden[k * n + j] = 1;
        }
      }
      included.push_back(from);
      child.ap.col_of_row[from] = -1;
      child.ap.row_of_col[to] = -1;
      if (!detail::augmentRow(w, child.forbidden, child.ap, from)) continue;
      detail::updateValue(w, child.ap);
      if (child.ap.value >= best_cost) continue;
      child_lb.push_back(child.ap.value);
      children.push_back(std::move(child));
    }
    // Depth first, the child with the least bound on top.
    std::vector<std::size_t> idx(children.size());
    for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
    std::sort(idx.begin(), idx.end(), [&](std::size_t x, std::size_t y) { return child_lb[x] > child_lb[y]; });
    for (std::size_t k : idx) {
      stack.push_back(std::move(children[k]));
      stack_lb.push_back(child_lb[k]);
    }
  }
  // The bound: the least over nodes still open (their subtrees hold every better tour).
  Cost lower = best_cost;
  for (Cost l : stack_lb) lower = std::min(lower, l);
  if (stop == StopReason::Completed)
    lower = best_cost;
  else
    lower = std::max(lower, std::min(root_lb, best_cost));
  Solution s = detail::finishSolution(c, mode, w, std::move(best), n == 1 ? 0 : lower);
  s.solver = "branch-and-bound";
  s.guarantees = branchAndBoundGuarantees();
  s.nodes = nodes;
  s.stop = stop;
  s.time_s = detail::elapsed(options, t0);
  OMNITOPO_ENSURES("ATSP-7", stop != StopReason::Completed || s.proven_optimal);
  return s;
}

}  // namespace omnitopo::atsp
