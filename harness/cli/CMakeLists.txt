# harness/cli: the `omnitopo` command-line tool. One file per subcommand (registerXCommand(CLI::App&)).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(omnitopo main.cpp atsp_command.cpp demo_command.cpp explore_command.cpp)
target_link_libraries(omnitopo PRIVATE omnitopo_core omnitopo_tsplib omnitopo_atsp omnitopo_explore CLI11::CLI11 nlohmann_json::nlohmann_json
  omnitopo_options)
