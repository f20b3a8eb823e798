# core/: pure value types and algorithms. std and Eigen only: no IO, clock, logging or globals.
add_library(omnitopo_core STATIC
  contract.cpp
  descriptor.cpp
  packed_descriptor.cpp
  visibility.cpp
  frontier.cpp
  openings.cpp
  spatial_hash.cpp
  state_bytes.cpp
  topo_graph.cpp
  topo_graph_state.cpp
)
target_link_libraries(omnitopo_core PUBLIC Eigen3::Eigen)
target_include_directories(omnitopo_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
