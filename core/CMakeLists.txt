# core/: pure value types and algorithms. std and Eigen only: no IO, clock, logging or globals.
add_library(omnitopo_core STATIC
  contract.cpp
)
target_link_libraries(omnitopo_core PUBLIC Eigen3::Eigen omnitopo_options)
