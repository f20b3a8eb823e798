# Without ROS (OMNITOPO_ROS=OFF) or in the fuzz flavour (clang with sanitizers over ROS libraries built by gcc is
# not worth it), none of this is built.
if(NOT OMNITOPO_WITH_ROS)
  return()
endif()
# app/ros: the ROS1 executables. omnitopo_node (the node: harness/ros's edge over the planner) and fake_drone (the
# simulator behind ROS topics, for the closed-loop test and for trying the node without a drone), with the launch
# file and the rviz config. ROS code is C++17 (ROS1's message headers do not build as C++20); what it needs of the
# C++20 planner and simulator comes through the ROS-free headers node_planner.h and drone_sim.h.
add_library(omnitopo_ros_parts STATIC drone_sim.cpp node_planner.cpp)
target_link_libraries(omnitopo_ros_parts PUBLIC omnitopo_explore omnitopo_bench omnitopo_harness)

add_executable(omnitopo_node omnitopo_node.cpp node_params.cpp)
target_link_libraries(omnitopo_node PRIVATE omnitopo_ros_parts omnitopo_ros)
add_executable(fake_drone fake_drone.cpp)
target_link_libraries(fake_drone PRIVATE omnitopo_ros_parts omnitopo_ros)
set_target_properties(omnitopo_node fake_drone PROPERTIES CXX_STANDARD 17)
