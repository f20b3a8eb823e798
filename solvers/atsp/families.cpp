#include "omnitopo/solvers/atsp/families.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "omnitopo/solvers/atsp/rng.h"

namespace omnitopo::atsp {

namespace {

struct Point {
  double x, y;
};

std::vector<Point> points(std::size_t n, detail::Rng& rng) {
  std::vector<Point> p(n);
  for (auto& q : p) q = {static_cast<double>(rng.below(1000)), static_cast<double>(rng.below(1000))};
  return p;
}

double distance(const Point& a, const Point& b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// True when every node reaches every other along the arcs with finite weight (two searches from node 0).
bool stronglyConnected(const std::vector<double>& w, std::size_t n) {
  for (const bool forward : {true, false}) {
    std::vector<char> seen(n, 0);
    std::vector<std::size_t> stack{0};
    seen[0] = 1;
    std::size_t reached = 1;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      for (std::size_t j = 0; j < n; ++j) {
        const double a = forward ? w[i * n + j] : w[j * n + i];
        if (seen[j] || !std::isfinite(a)) continue;
        seen[j] = 1;
        ++reached;
        stack.push_back(j);
      }
    }
    if (reached != n) return false;
  }
  return true;
}

CostMatrix road(std::size_t n, detail::Rng& rng) {
  const std::vector<Point> p = points(n, rng);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> w(n * n, inf);
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    const std::size_t k = std::min<std::size_t>(4, n - 1);
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k + 1), order.end(),
                      [&](std::size_t a, std::size_t b) {
                        const double da = distance(p[i], p[a]), db = distance(p[i], p[b]);
                        return da != db ? da < db : a < b;
                      });
    for (std::size_t r = 0; r <= k; ++r) {
      const std::size_t j = order[r];
      if (j == i) continue;
      const double d = distance(p[i], p[j]);  // a street both ways, each with its own slowness
      w[i * n + j] = std::min(w[i * n + j], d * (1.0 + 0.5 * rng.below(1000) / 1000.0));
      w[j * n + i] = std::min(w[j * n + i], d * (1.0 + 0.5 * rng.below(1000) / 1000.0));
    }
  }
  // Nearest-neighbour streets can leave islands: join each component to node 0's by its closest pair.
  while (!stronglyConnected(w, n)) {
    std::vector<char> seen(n, 0);
    std::vector<std::size_t> stack{0};
    seen[0] = 1;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      for (std::size_t j = 0; j < n; ++j)
        if (!seen[j] && std::isfinite(w[i * n + j]) && std::isfinite(w[j * n + i])) {
          seen[j] = 1;
          stack.push_back(j);
        }
    }
    std::size_t bi = 0, bj = 0;
    double best = inf;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (seen[i] && !seen[j] && distance(p[i], p[j]) < best) {
          best = distance(p[i], p[j]);
          bi = i;
          bj = j;
        }
    w[bi * n + bj] = w[bj * n + bi] = best;
  }
  // One-way streets: drop a fifth of the directions where the graph stays strongly connected.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j || !std::isfinite(w[i * n + j]) || rng.below(5) != 0) continue;
      const double keep = w[i * n + j];
      w[i * n + j] = inf;
      if (!stronglyConnected(w, n)) w[i * n + j] = keep;
    }
  for (std::size_t k = 0; k < n; ++k)  // Floyd-Warshall: the cost of the best route between every pair
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) w[i * n + j] = std::min(w[i * n + j], w[i * n + k] + w[k * n + j]);
  std::vector<Cost> c(n * n, 0);
  for (std::size_t i = 0; i < n * n; ++i) c[i] = std::isfinite(w[i]) ? static_cast<Cost>(std::lround(w[i])) : 0;
  return CostMatrix::fromRowMajor(n, std::move(c)).value();
}

}  // namespace

std::vector<Family> allFamilies() { return {Family::Uniform, Family::NearSymmetric, Family::Road}; }

std::string_view familyName(Family f) {
  switch (f) {
    case Family::Uniform: return "uniform";
    case Family::NearSymmetric: return "near-symmetric";
    case Family::Road: return "road";
  }
  return "?";
}

CostMatrix generateInstance(Family family, std::size_t n, std::uint64_t seed) {
  OMNITOPO_EXPECTS("ATSP-1", n >= 1 && n <= kMaxNodes);
  detail::Rng rng(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(family) + 1);
  std::vector<Cost> c(n * n, 0);
  switch (family) {
    case Family::Uniform:
      for (auto& x : c) x = rng.below(1000);
      break;
    case Family::NearSymmetric: {
      const std::vector<Point> p = points(n, rng);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
          const double d = distance(p[i], p[j]);
          c[i * n + j] = static_cast<Cost>(std::lround(d * (1.0 + 0.05 * rng.below(1000) / 1000.0)));
        }
      break;
    }
    case Family::Road: return road(n, rng);
  }
  return CostMatrix::fromRowMajor(n, std::move(c)).value();
}

}  // namespace omnitopo::atsp
