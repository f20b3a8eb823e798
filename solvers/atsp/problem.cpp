#include <algorithm>
#include <cmath>
#include <string>

#include "omnitopo/solvers/atsp/problem.h"
#include "omnitopo/solvers/atsp/work_matrix.h"

namespace omnitopo::atsp {

Status Options::validate() const {
  if (std::isnan(time_limit_s) || time_limit_s < 0.0)
    return Error{"must be >= 0 seconds (infinity for none)", "time_limit_s"};
  if (node_limit == 0) return Error{"must be >= 1", "node_limit"};
  if (memory_limit_bytes == 0) return Error{"must be > 0", "memory_limit_bytes"};
  return Ok{};
}

Status validateMode(const CostMatrix& c, const Mode& mode) {
  if (mode.start >= c.size())
    return Error{"start " + std::to_string(mode.start) + " is not a node (n = " + std::to_string(c.size()) + ")",
                 "mode.start"};
  return Ok{};
}

bool isValidOrder(std::size_t n, const Mode& mode, const std::vector<std::size_t>& order) {
  if (order.size() != n || n == 0 || order[0] != mode.start) return false;
  std::vector<bool> seen(n, false);
  for (std::size_t v : order) {
    if (v >= n || seen[v]) return false;
    seen[v] = true;
  }
  return true;
}

Cost tourCost(const CostMatrix& c, const Mode& mode, const std::vector<std::size_t>& order) {
  OMNITOPO_EXPECTS("ATSP-2", isValidOrder(c.size(), mode, order));
  const std::size_t n = order.size();
  const std::size_t arcs = mode.kind == TourKind::Closed ? n : n - 1;
  Cost sum = 0;
  for (std::size_t k = 0; k < arcs && n > 1; ++k) {
    const Cost a = c(order[k], order[(k + 1) % n]);
    if (a == kUnreachable) return kUnreachable;
    sum += a;  // n * kMaxArcCost fits: no overflow
  }
  return sum;
}

double gapPercent(const Solution& s) {
  if (s.proven_optimal || s.cost == s.lower_bound) return 0.0;
  if (s.cost == kUnreachable || s.lower_bound == kUnreachable) return std::numeric_limits<double>::infinity();
  if (s.lower_bound <= 0) return std::numeric_limits<double>::infinity();
  return 100.0 * static_cast<double>(s.cost - s.lower_bound) / static_cast<double>(s.lower_bound);
}

void checkSolution(const CostMatrix& c, const Mode& mode, const Solution& s) {
  OMNITOPO_ENSURES("ATSP-2", isValidOrder(c.size(), mode, s.order));
  OMNITOPO_ENSURES("ATSP-3", s.cost == tourCost(c, mode, s.order));
  OMNITOPO_ENSURES("ATSP-4", s.lower_bound >= 0 && s.lower_bound <= s.cost);
  OMNITOPO_ENSURES("ATSP-4", !s.proven_optimal || s.lower_bound == s.cost);
}

namespace detail {

Cost WorkMatrix::cycleCost(const std::vector<std::size_t>& order) const {
  Cost sum = 0;
  for (std::size_t k = 0; k < order.size() && n > 1; ++k) sum += (*this)(order[k], order[(k + 1) % n]);
  return sum;
}

WorkMatrix makeWorkMatrix(const CostMatrix& c, const Mode& mode) {
  OMNITOPO_EXPECTS("ATSP-5", mode.start < c.size());
  WorkMatrix m;
  m.n = c.size();
  m.start = mode.start;
  m.w.assign(m.n * m.n, 0);
  const bool open = mode.kind == TourKind::OpenPath;
  Cost max_finite = 0;
  for (std::size_t i = 0; i < m.n; ++i)
    for (std::size_t j = 0; j < m.n; ++j)
      if (i != j && !(open && j == mode.start) && c(i, j) != kUnreachable) max_finite = std::max(max_finite, c(i, j));
  m.big = static_cast<Cost>(m.n) * max_finite + 1;  // <= kMaxNodes * kMaxArcCost + 1
  for (std::size_t i = 0; i < m.n; ++i)
    for (std::size_t j = 0; j < m.n; ++j) {
      if (i == j) continue;
      if (open && j == mode.start)
        m.w[i * m.n + j] = 0;  // the return arc is free: closed tour on it == open path (ATSP-5)
      else
        m.w[i * m.n + j] = c(i, j) == kUnreachable ? m.big : c(i, j);
    }
  return m;
}

Solution finishSolution(const CostMatrix& c, const Mode& mode, const WorkMatrix& w, std::vector<std::size_t> cycle,
                        Cost work_lower_bound) {
  const auto it = std::find(cycle.begin(), cycle.end(), mode.start);
  OMNITOPO_EXPECTS("ATSP-2", it != cycle.end());
  std::rotate(cycle.begin(), it, cycle.end());
  Solution s;
  s.order = std::move(cycle);
  s.cost = tourCost(c, mode, s.order);
  const Cost work_cost = w.cycleCost(s.order);
  // The work cost of an all-finite order equals its real cost; with an unreachable arc it is >= big.
  OMNITOPO_ENSURES("ATSP-5", (s.cost == kUnreachable) == (work_cost >= w.big));
  OMNITOPO_ENSURES("ATSP-5", s.cost == kUnreachable || s.cost == work_cost);
  const Cost lb = std::min(work_lower_bound, work_cost);
  s.proven_optimal = lb >= work_cost;
  if (lb >= w.big)
    s.lower_bound = kUnreachable;  // every order uses an unreachable arc
  else
    s.lower_bound = std::min(std::max<Cost>(lb, 0), s.cost);
  checkSolution(c, mode, s);
  return s;
}

double clockNow(const Options& o) { return o.now_s ? o.now_s() : 0.0; }
double elapsed(const Options& o, double t0) { return o.now_s ? std::max(0.0, o.now_s() - t0) : 0.0; }
bool hasTimeBudget(const Options& o) { return o.now_s && std::isfinite(o.time_limit_s); }
bool outOfTime(const Options& o, double t0) {
  return o.now_s && std::isfinite(o.time_limit_s) && o.now_s() - t0 >= o.time_limit_s;
}

}  // namespace detail
}  // namespace omnitopo::atsp
