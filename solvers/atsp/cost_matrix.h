#pragma once
// A validated square ATSP cost matrix: integer arc costs, an explicit "unreachable" value, diagonal ignored.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "omnitopo/core/result.h"

namespace omnitopo::atsp {

/// Arc cost: a non-negative integer (TSPLIB's convention), or kUnreachable.
using Cost = std::int64_t;
/// The "no arc" value; never summed: a tour using it has cost kUnreachable.
inline constexpr Cost kUnreachable = std::numeric_limits<Cost>::max();
/// Largest finite arc cost accepted (so that n * kMaxArcCost * kMaxNodes cannot overflow an int64).
inline constexpr Cost kMaxArcCost = 1'000'000'000;
/// Largest matrix accepted (16 MiB of int64 cells per 1024^2; bigger is not an in-flight ATSP).
inline constexpr std::size_t kMaxNodes = 2048;

/// Square matrix of arc costs c(i, j), row-major. Invariant (ATSP-1): 1 <= n <= kMaxNodes and every
/// off-diagonal entry is in [0, kMaxArcCost] or kUnreachable; the diagonal is ignored (stored as 0).
class CostMatrix {
 public:
  /// Validates and builds from n*n row-major values; errors name the offending row and column.
  static Result<CostMatrix> fromRowMajor(std::size_t n, std::vector<Cost> values);
  /// Validates and builds from rows (each must have rows.size() entries).
  static Result<CostMatrix> fromRows(const std::vector<std::vector<Cost>>& rows);

  /// Number of nodes n.
  std::size_t size() const noexcept { return n_; }
  /// c(i, j); precondition i, j < n. The diagonal reads 0.
  Cost operator()(std::size_t i, std::size_t j) const {
    OMNITOPO_EXPECTS("ATSP-1", i < n_ && j < n_);
    return c_[i * n_ + j];
  }
  /// True when the arc i -> j exists (i != j and c(i, j) != kUnreachable).
  bool reachable(std::size_t i, std::size_t j) const { return i != j && (*this)(i, j) != kUnreachable; }
  /// Checks the ATSP-1 invariant (contract violation if broken).
  void checkInvariants() const;

 private:
  CostMatrix(std::size_t n, std::vector<Cost> c) : n_(n), c_(std::move(c)) {}
  std::size_t n_ = 0;
  std::vector<Cost> c_;
};

}  // namespace omnitopo::atsp
