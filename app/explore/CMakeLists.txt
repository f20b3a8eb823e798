# app/explore: the simulated exploration run (depth source → policy → vehicle), its config and its report files.
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
add_library(omnitopo_explore STATIC
  depth_source.cpp
  run_config.cpp
  run_config_keys.cpp
  run_identity.cpp
  checkpoint_file.cpp
  run_report.cpp
  simulation.cpp
)
target_link_libraries(omnitopo_explore PUBLIC omnitopo_harness omnitopo_planner omnitopo_dense omnitopo_sim omnitopo_plot nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp)
