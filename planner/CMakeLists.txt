# planner/: graph search, global target selection, trajectories and the exploration loop. Pure: no IO, clock
# reads only through an injected function, no globals.
# The trajectory type stands alone: the local planner (planner/local) builds on it and the explorer on both.
add_library(omnitopo_trajectory STATIC trajectory.cpp trajectory_state.cpp vehicle_limits.cpp)
target_link_libraries(omnitopo_trajectory PUBLIC omnitopo_core)
add_library(omnitopo_planner STATIC
  explorer.cpp
  explorer_config.cpp
  explorer_phases.cpp
  explorer_state.cpp
  follower_motion.cpp
  motion.cpp
  motion_state.cpp
  optimised_motion.cpp
  global_planner.cpp
  guide_progress.cpp
  graph_search.cpp
  path_shortcut.cpp
)
target_link_libraries(omnitopo_planner PUBLIC omnitopo_core omnitopo_atsp omnitopo_trajectory omnitopo_local)
omnitopo_add_subdirectories()
