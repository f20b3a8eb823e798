# planner/local: the local planner — local grid from one frame, front end (OMPL RRT-Connect where the guide is
# blocked), B-spline optimisation (NLopt or Ipopt) and the certificate. Pure: no IO, clock only injected.
add_library(omnitopo_local STATIC
  certificate.cpp
  front_end.cpp
  local_grid.cpp
  local_planner.cpp
  local_planner_state.cpp
  reference_timing.cpp
)
target_link_libraries(omnitopo_local PUBLIC omnitopo_trajectory omnitopo_trajopt omnitopo_ompl_front)
