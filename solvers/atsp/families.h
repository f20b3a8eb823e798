#pragma once
// Seeded families of ATSP instances for tests and benchmarks, so that the heuristic is judged on instances
// it was not tuned on: uniform random costs, near-symmetric plane distances, and shortest paths through a
// sparse directed road graph in the plane (the kind of matrix the explorer's A* costs give). Pure: the
// same (family, n, seed) gives the same matrix on every platform (a fixed splitmix64 stream).

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "omnitopo/solvers/atsp/cost_matrix.h"

namespace omnitopo::atsp {

/// The generated kinds of instance.
enum class Family {
  Uniform,        ///< c(i,j) uniform in [0, 1000): the assignment bound is nearly tight
  NearSymmetric,  ///< plane distance (points in a 1000 x 1000 square) plus up to 5 % asymmetric noise
  Road,           ///< shortest paths through a directed graph of each point's 4 nearest neighbours, each
                  ///< direction with its own cost (distance times 1 to 1.5) and a fifth of them one-way
};

/// Every family, in the order above.
std::vector<Family> allFamilies();
/// "uniform", "near-symmetric", "road".
std::string_view familyName(Family f);

/// The instance of `family` with n nodes (1 <= n <= kMaxNodes) drawn from `seed`. Road matrices are
/// strongly connected (a one-way street is only kept when the graph stays so), so every arc is finite.
CostMatrix generateInstance(Family family, std::size_t n, std::uint64_t seed);

}  // namespace omnitopo::atsp
