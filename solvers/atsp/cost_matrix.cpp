#include "omnitopo/solvers/atsp/cost_matrix.h"

#include <string>

namespace omnitopo::atsp {

namespace {
bool validArc(Cost c) { return c == kUnreachable || (c >= 0 && c <= kMaxArcCost); }
}  // namespace

Result<CostMatrix> CostMatrix::fromRowMajor(std::size_t n, std::vector<Cost> values) {
  if (n == 0) return Error{"the cost matrix is empty (n = 0)", "n"};
  if (n > kMaxNodes)
    return Error{"n = " + std::to_string(n) + " exceeds kMaxNodes = " + std::to_string(kMaxNodes), "n"};
  if (values.size() != n * n)
    return Error{"expected n*n = " + std::to_string(n * n) + " values, got " + std::to_string(values.size()), "values"};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      Cost& c = values[i * n + j];
      if (i == j) {
        c = 0;  // TSPLIB stores a sentinel there; a tour never uses it.
        continue;
      }
      if (!validArc(c))
        return Error{
            "cost " + std::to_string(c) + " is neither in [0, " + std::to_string(kMaxArcCost) + "] nor kUnreachable",
            "c(" + std::to_string(i) + "," + std::to_string(j) + ")"};
    }
  }
  CostMatrix m(n, std::move(values));
  m.checkInvariants();
  return m;
}

Result<CostMatrix> CostMatrix::fromRows(const std::vector<std::vector<Cost>>& rows) {
  const std::size_t n = rows.size();
  std::vector<Cost> values;
  values.reserve(n * n);
  for (std::size_t i = 0; i < n; ++i) {
    if (rows[i].size() != n)
      return Error{"row has " + std::to_string(rows[i].size()) + " entries, expected " + std::to_string(n),
                   "row " + std::to_string(i)};
    values.insert(values.end(), rows[i].begin(), rows[i].end());
  }
  return fromRowMajor(n, std::move(values));
}

void CostMatrix::checkInvariants() const {
  OMNITOPO_INVARIANT("ATSP-1", n_ >= 1 && n_ <= kMaxNodes && c_.size() == n_ * n_);
#ifdef OMNITOPO_CHECKED
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = 0; j < n_; ++j)
      OMNITOPO_INVARIANT("ATSP-1", i == j ? c_[i * n_ + j] == 0 : validArc(c_[i * n_ + j]));
#endif
}

}  // namespace omnitopo::atsp
