#include "planner/graph_search.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

namespace omnitopo::planner {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using Item = std::pair<double, std::uint32_t>;  // (priority, id); ties broken by id: deterministic
using MinQueue = std::priority_queue<Item, std::vector<Item>, std::greater<>>;
}  // namespace

std::optional<GraphPath> shortestPath(const TopoGraph& g, NodeId from, NodeId to) {
  const Node* start = g.find(from);
  const Node* goal = g.find(to);
  if (!start || !goal) return std::nullopt;
  const std::size_t n = g.idCount();
  std::vector<double> dist(n, kInf);
  std::vector<std::uint32_t> prev(n, NodeId::kInvalid);
  std::vector<bool> closed(n, false);
  auto h = [&](std::uint32_t id) { return (g.find(NodeId{id})->position_W - goal->position_W).norm(); };
  MinQueue open;
  dist[from.value] = 0.0;
  open.push({h(from.value), from.value});
  while (!open.empty()) {
    const auto [f, cur] = open.top();
    open.pop();
    if (closed[cur]) continue;
    closed[cur] = true;
    if (cur == to.value) break;
    for (const Edge& e : g.find(NodeId{cur})->adjacent) {
      const double d = dist[cur] + e.cost;
      if (d < dist[e.to.value]) {
        dist[e.to.value] = d;
        prev[e.to.value] = cur;
        open.push({d + h(e.to.value), e.to.value});
      }
    }
  }
  if (dist[to.value] == kInf) return std::nullopt;
  GraphPath path;
  path.cost = dist[to.value];
  for (std::uint32_t v = to.value; v != NodeId::kInvalid; v = prev[v]) path.nodes.push_back(NodeId{v});
  std::reverse(path.nodes.begin(), path.nodes.end());
  OMNITOPO_ENSURES("PLAN-1", path.nodes.front() == from && path.nodes.back() == to);
  return path;
}

std::vector<double> distancesFrom(const TopoGraph& g, NodeId from) {
  std::vector<double> dist(g.idCount(), kInf);
  if (!g.find(from)) return dist;
  MinQueue open;
  dist[from.value] = 0.0;
  open.push({0.0, from.value});
  while (!open.empty()) {
    const auto [d, cur] = open.top();
    open.pop();
    if (d > dist[cur]) continue;
    for (const Edge& e : g.find(NodeId{cur})->adjacent) {
      const double nd = d + e.cost;
      if (nd < dist[e.to.value]) {
        dist[e.to.value] = nd;
        open.push({nd, e.to.value});
      }
    }
  }
  return dist;
}

}  // namespace omnitopo::planner
