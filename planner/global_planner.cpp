#include "omnitopo/planner/global_planner.h"

#include <algorithm>
#include <cmath>

#include "omnitopo/solvers/atsp/solve.h"

namespace omnitopo::planner {

Status GlobalPlannerConfig::validate() const {
  if (atsp_node_limit < 1) return Error{"must be at least 1", "global.atsp_node_limit"};
  return Ok{};
}

std::optional<GlobalPlan> planGlobal(const TopoGraph& g, NodeId current, const std::vector<NodeId>& excluded,
                                     const GlobalPlannerConfig& cfg, const atsp::Options& atsp_options,
                                     const EdgeSet& avoid) {
  const Node* cur = g.find(current);
  OMNITOPO_EXPECTS("PLAN-2", cur != nullptr);
  auto isExcluded = [&](NodeId id) { return std::find(excluded.begin(), excluded.end(), id) != excluded.end(); };

  if (cfg.nearest_neighbour_first) {
    std::optional<NodeId> best;
    for (NodeId f : g.frontierNeighbours(current))
      if (!isExcluded(f) && !avoid.contains(current, f) &&
          (!best || g.edgeCost(current, f) < g.edgeCost(current, *best)))
        best = f;
    if (best) {
      GlobalPlan plan;
      plan.target = *best;
      plan.path = {{current, *best}, g.edgeCost(current, *best)};
      return plan;
    }
  }

  // Reachable frontiers and their shortest-path costs (metres, as integer millimetres for the solver).
  const std::vector<double> from_current = distancesFrom(g, current, avoid);
  std::vector<NodeId> frontiers;
  for (NodeId f : g.frontierIds())
    if (!isExcluded(f) && std::isfinite(from_current[f.value])) frontiers.push_back(f);
  if (frontiers.empty()) return std::nullopt;

  const std::size_t n = frontiers.size() + 1;
  std::vector<atsp::Cost> costs(n * n, 0);
  auto mm = [](double metres) { return static_cast<atsp::Cost>(std::llround(metres * 1000.0)); };
  for (std::size_t j = 1; j < n; ++j) costs[j] = mm(from_current[frontiers[j - 1].value]);
  for (std::size_t i = 1; i < n; ++i) {
    const std::vector<double> d = distancesFrom(g, frontiers[i - 1], avoid);
    costs[i * n] = 0;  // open path: the return to the start is free
    for (std::size_t j = 1; j < n; ++j)
      if (i != j)
        costs[i * n + j] =
            std::isfinite(d[frontiers[j - 1].value]) ? mm(d[frontiers[j - 1].value]) : atsp::kUnreachable;
  }
  GlobalPlan plan;
  if (n == 2) {
    plan.target = frontiers[0];
    plan.tour = frontiers;
    plan.proven_optimal = true;
  } else {
    atsp::Options opt = atsp_options;
    opt.node_limit = cfg.atsp_node_limit;
    opt.seed = cfg.seed;
    const auto matrix = atsp::CostMatrix::fromRowMajor(n, std::move(costs));
    OMNITOPO_EXPECTS("PLAN-2", matrix.ok());
    const auto sol = atsp::solve(matrix.value(), atsp::Mode::openFrom(0), opt);
    OMNITOPO_EXPECTS("PLAN-2", sol.ok());
    for (std::size_t k = 1; k < sol.value().order.size(); ++k) plan.tour.push_back(frontiers[sol.value().order[k] - 1]);
    plan.target = plan.tour.front();
    plan.proven_optimal = sol.value().proven_optimal;
  }
  plan.used_atsp = true;
  auto path = shortestPath(g, current, plan.target, avoid);
  OMNITOPO_ENSURES("PLAN-2", path.has_value());
  plan.path = std::move(*path);
  return plan;
}

}  // namespace omnitopo::planner
