#include "omnitopo/solvers/atsp/initial_tour.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>

namespace omnitopo::atsp::detail {

std::vector<int> greedyCycle(const WorkMatrix& w, const std::vector<Arc>& arcs, Rng& rng, int noise_permille) {
  const int n = static_cast<int>(w.n);
  OMNITOPO_EXPECTS("ATSP-8", n >= 1 && noise_permille >= 0);
  struct Keyed {
    Cost key;
    int index;
  };
  std::vector<Keyed> order(arcs.size());
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    const Arc a = arcs[k];
    OMNITOPO_EXPECTS("ATSP-8", a.from >= 0 && a.from < n && a.to >= 0 && a.to < n && a.from != a.to);
    // Costs are at most w.big < 2^42 (kMaxNodes * kMaxArcCost + 1), so cost * 2000 cannot overflow.
    order[k] = {
        w(static_cast<std::size_t>(a.from), static_cast<std::size_t>(a.to)) * (1000 + rng.below(noise_permille + 1)),
        static_cast<int>(k)};
  }
  std::sort(order.begin(), order.end(),
            [](const Keyed& x, const Keyed& y) { return x.key != y.key ? x.key < y.key : x.index < y.index; });
  std::vector<int> next(n, -1), prev(n, -1), root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  int linked = 0;
  for (const Keyed& o : order) {
    const Arc a = arcs[static_cast<std::size_t>(o.index)];
    if (next[a.from] >= 0 || prev[a.to] >= 0 || find(a.from) == find(a.to)) continue;
    next[a.from] = a.to;
    prev[a.to] = a.from;
    root[find(a.from)] = find(a.to);
    if (++linked == n - 1) break;
  }
  std::vector<int> cycle;
  cycle.reserve(static_cast<std::size_t>(n));
  std::vector<char> placed(n, 0);
  int head = 0;
  while (prev[head] >= 0) head = prev[head];
  while (true) {
    int last = head;
    for (int v = head; v >= 0; v = next[v]) {
      cycle.push_back(v);
      placed[v] = 1;
      last = v;
    }
    if (static_cast<int>(cycle.size()) == n) break;
    head = -1;  // the unused path whose first node `last` reaches cheapest
    for (int v = 0; v < n; ++v)
      if (!placed[v] && prev[v] < 0 &&
          (head < 0 || w(static_cast<std::size_t>(last), static_cast<std::size_t>(v)) <
                           w(static_cast<std::size_t>(last), static_cast<std::size_t>(head))))
        head = v;
  }
  OMNITOPO_ENSURES("ATSP-8", static_cast<int>(cycle.size()) == n);
  return cycle;
}

}  // namespace omnitopo::atsp::detail
