# solvers/atsp: asymmetric TSP in memory (Held-Karp, branch-and-bound with an assignment bound, LKH-style
# local search) behind one small interface. Pure: no IO, no clock reads, no globals.
add_library(omnitopo_atsp STATIC
  assignment.cpp
  branch_and_bound.cpp
  cost_matrix.cpp
  families.cpp
  held_karp.cpp
  initial_tour.cpp
  local_search.cpp
  problem.cpp
  solve.cpp
)
target_link_libraries(omnitopo_atsp PUBLIC omnitopo_core)
