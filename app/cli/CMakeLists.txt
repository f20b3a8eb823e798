# The fuzz flavour builds no ROS code, so no command line either (the fuzz targets do not need it).
if(OMNITOPO_FUZZ)
  return()
endif()
# app/cli: the `omnitopo` command-line tool. One file per subcommand (registerXCommand(CLI::App&)).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# `replay` and `explore --bag` need librosbag: without ROS they are the same commands saying so.
if(OMNITOPO_WITH_ROS)
  set(omnitopo_bag_source bag_commands.cpp)
  set(omnitopo_bag_libs omnitopo_ros)
else()
  set(omnitopo_bag_source bag_commands_without_ros.cpp)
  set(omnitopo_bag_libs)
endif()
add_executable(omnitopo main.cpp atsp_command.cpp ${omnitopo_bag_source} bench_command.cpp config_command.cpp data_dir.cpp demo_command.cpp depth_command.cpp explore_command.cpp)
target_link_libraries(omnitopo PRIVATE omnitopo_core omnitopo_tsplib omnitopo_atsp omnitopo_explore omnitopo_depth_run omnitopo_bench ${omnitopo_bag_libs} CLI11::CLI11 nlohmann_json::nlohmann_json)
# `bench` and `explore` find the data folder's worlds (overridden by $OMNITOPO_DATA_DIR or --data).
set_source_files_properties(data_dir.cpp PROPERTIES COMPILE_DEFINITIONS OMNITOPO_DATA_DIR="${OMNITOPO_DATA_DIR}")
