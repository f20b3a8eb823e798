# baselines/dense: the dense-grid baseline (FUEL-style frontier explorer), a second planner::ExplorationPolicy.
add_library(omnitopo_dense STATIC
  dense_explorer.cpp
  frame_fusion.cpp
  frontier_map.cpp
  nav_slice.cpp
  occupancy_grid.cpp
  viewpoint.cpp
)
target_link_libraries(omnitopo_dense PUBLIC omnitopo_planner omnitopo_atsp omnitopo_core)
