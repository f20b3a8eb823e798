# planner/: graph search, global target selection, trajectories and the exploration loop. Pure: no IO, clock
# reads only through an injected function, no globals.
add_library(omnitopo_planner STATIC
  explorer.cpp
  global_planner.cpp
  graph_search.cpp
  trajectory.cpp
)
target_link_libraries(omnitopo_planner PUBLIC omnitopo_core omnitopo_atsp)
omnitopo_add_subdirectories()
