# harness/cli: the `omnitopo` command-line tool. One file per subcommand (registerXCommand(CLI::App&)).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(omnitopo main.cpp atsp_command.cpp bench_command.cpp demo_command.cpp explore_command.cpp)
target_link_libraries(omnitopo PRIVATE omnitopo_core omnitopo_tsplib omnitopo_atsp omnitopo_explore omnitopo_bench CLI11::CLI11 nlohmann_json::nlohmann_json
  omnitopo_options)
# `bench` runs the worlds of the shared folder (overridden by $OMNITOPO_SHARED_DIR or --shared).
set_source_files_properties(bench_command.cpp PROPERTIES COMPILE_DEFINITIONS OMNITOPO_SHARED_DIR="${OMNITOPO_SHARED_DIR}")
