# harness/: the edge to a vehicle. The exploration loop over a FrameSource and a CommandSink (the simulator is one
# implementation, the ROS node another), and what a real vehicle's data needs before the planner sees it: pairing
# clouds with odometry, point-cloud decoding, setpoints and the watchdogs. No ROS here: harness/ros adapts it.
add_library(omnitopo_harness STATIC
  clock.cpp
  cloud_decoding.cpp
  edge_config.cpp
  exploration_loop.cpp
  marker_scene.cpp
  odometry_buffer.cpp
  supervisor.cpp
)
target_link_libraries(omnitopo_harness PUBLIC omnitopo_planner omnitopo_local)
if(NOT OMNITOPO_FUZZ)
  omnitopo_add_subdirectories()
endif()
