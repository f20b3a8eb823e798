#pragma once
// Internal: the local search's starting tours. Greedy arc insertion (the cheapest arc whose tail has no
// successor and whose head no predecessor yet, unless it would close a cycle) over the candidate arcs,
// in an order perturbed by seeded noise so that every seed and every restart starts elsewhere; the paths
// it leaves are chained nearest first. On TSPLIB its local optima are 1-4% above the optimum where
// nearest neighbour's are 2-10% (kro124p 3.4% against 9.7%).

#include <vector>

#include "omnitopo/solvers/atsp/rng.h"
#include "omnitopo/solvers/atsp/work_matrix.h"

namespace omnitopo::atsp::detail {

/// An arc from -> to of the work matrix (node indices).
struct Arc {
  int from;
  int to;
};

/// Greedy cycle over `arcs`, taken by increasing w(from, to) * (1000 + u) with u uniform in
/// [0, noise_permille] drawn from rng once per arc (ties by position in `arcs`); the resulting paths are then
/// chained from the one holding node 0, each to the unused path whose first node its last node reaches
/// cheapest. Returns every node of w exactly once (a Hamiltonian cycle, starting at node 0's path).
/// Precondition: w.n >= 1, every arc's ends in [0, w.n) and distinct.
std::vector<int> greedyCycle(const WorkMatrix& w, const std::vector<Arc>& arcs, Rng& rng, int noise_permille);

}  // namespace omnitopo::atsp::detail
