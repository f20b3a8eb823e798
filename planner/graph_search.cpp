#include "omnitopo/planner/graph_search.h"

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

std::uint64_t EdgeSet::key(NodeId a, NodeId b) {
  const std::uint64_t lo = std::min(a.value, b.value), hi = std::max(a.value, b.value);
  return (lo << 32U) | hi;
}

void EdgeSet::insert(NodeId a, NodeId b) {
  const std::uint64_t k = key(a, b);
  const auto it = std::lower_bound(keys_.begin(), keys_.end(), k);
  if (it == keys_.end() || *it != k) keys_.insert(it, k);
}

void EdgeSet::saveState(StateWriter& out) const {
  out.vector(keys_, [](StateWriter& w, std::uint64_t k) { w.u64(k); });
}

void EdgeSet::loadState(StateReader& in) {
  in.vector(keys_, "blocked_edges", 8, [](StateReader& r, std::uint64_t& k) { k = r.u64("blocked_edges.key"); });
  if (in.ok() && std::adjacent_find(keys_.begin(), keys_.end(), std::greater_equal<>()) != keys_.end()) {
    in.failAt("blocked edges must be ascending and distinct", "blocked_edges");
    keys_.clear();
  }
}

bool EdgeSet::contains(NodeId a, NodeId b) const {
  return !keys_.empty() && std::binary_search(keys_.begin(), keys_.end(), key(a, b));
}

std::optional<GraphPath> shortestPath(const TopoGraph& g, NodeId from, NodeId to, const EdgeSet& avoid) {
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
      if (avoid.contains(NodeId{cur}, e.to)) continue;
      const double d = dist[cur] + g.edgeCost(NodeId{cur}, e.to);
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

std::vector<double> distancesFrom(const TopoGraph& g, NodeId from, const EdgeSet& avoid) {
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
      if (avoid.contains(NodeId{cur}, e.to)) continue;
      const double nd = d + g.edgeCost(NodeId{cur}, e.to);
      if (nd < dist[e.to.value]) {
        dist[e.to.value] = nd;
        open.push({nd, e.to.value});
      }
    }
  }
  return dist;
}

}  // namespace omnitopo::planner
