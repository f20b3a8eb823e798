#pragma once
// Test support for solvers/atsp: a brute-force oracle and rapidcheck generators of cost matrices.

#include <rapidcheck.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "omnitopo/solvers/atsp/solve.h"

namespace omnitopo::atsp::test {

/// Least tourCost over every order from mode.start (n <= 9), by enumeration: the oracle.
inline Cost bruteForce(const CostMatrix& c, const Mode& mode) {
  std::vector<std::size_t> order(c.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::swap(order[0], order[mode.start]);
  std::sort(order.begin() + 1, order.end());
  Cost best = kUnreachable;
  do {
    best = std::min(best, tourCost(c, mode, order));
  } while (std::next_permutation(order.begin() + 1, order.end()));
  return best;
}

/// One arc cost in a mix that exercises the corners: zeros and ties, large values, unreachable pairs.
inline rc::Gen<Cost> genArc() {
  return rc::gen::weightedOneOf<Cost>({
      {4, rc::gen::inRange<Cost>(0, 4)},                                 // zeros and ties
      {4, rc::gen::inRange<Cost>(0, 1000)},                              // ordinary
      {1, rc::gen::inRange<Cost>(kMaxArcCost - 1000, kMaxArcCost + 1)},  // large
      {1, rc::gen::just(kUnreachable)},                                  // missing arc
  });
}

/// A random valid matrix with n in [lo, hi].
inline rc::Gen<CostMatrix> genMatrix(std::size_t lo, std::size_t hi) {
  return rc::gen::mapcat(rc::gen::inRange(lo, hi + 1), [](std::size_t n) {
    return rc::gen::map(rc::gen::container<std::vector<Cost>>(n * n, genArc()),
                        [n](std::vector<Cost> v) { return CostMatrix::fromRowMajor(n, std::move(v)).value(); });
  });
}

/// Closed or open mode with a start in [0, n).
inline rc::Gen<Mode> genMode(std::size_t n) {
  return rc::gen::apply([](bool open, std::size_t start) { return open ? Mode::openFrom(start) : Mode::closed(start); },
                        rc::gen::arbitrary<bool>(), rc::gen::inRange<std::size_t>(0, n));
}

/// The matrix with the column of `start` zeroed (every return arc free, and reachable).
inline CostMatrix zeroReturnColumn(const CostMatrix& c, std::size_t start) {
  std::vector<Cost> v(c.size() * c.size());
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = 0; j < c.size(); ++j) v[i * c.size() + j] = j == start ? 0 : c(i, j);
  return CostMatrix::fromRowMajor(c.size(), std::move(v)).value();
}

}  // namespace omnitopo::atsp::test
