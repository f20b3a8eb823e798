# harness/ros: the ROS1 adapter over the harness (Debian's roscpp and librosbag). Message packages Debian lacks
# (quadrotor_msgs, mavros_msgs) are generated from msg/ with Debian's gencpp; the executables are in app/ros.
# Only roscpp and rosbag are found by package (in the top CMakeLists.txt, with OMNITOPO_ROS): the message packages'
# CMake configs pull in catkin, which takes over testing and the output folders. Their headers are in /usr/include
# and need no library.
if(NOT OMNITOPO_WITH_ROS)
  return()
endif()
find_package(nlohmann_json REQUIRED)

set(OMNITOPO_MSG_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(omnitopo_msg_headers)
foreach(msg quadrotor_msgs/PositionCommand mavros_msgs/PositionTarget)
  get_filename_component(pkg ${msg} DIRECTORY)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/msg/${msg}.msg)
  set(out ${OMNITOPO_MSG_GEN}/${msg}.h)
  add_custom_command(OUTPUT ${out}
    COMMAND /usr/bin/python3 /usr/lib/gencpp/gen_cpp.py ${src} -p ${pkg} -o ${OMNITOPO_MSG_GEN}/${pkg}
            -I ${pkg}:${CMAKE_CURRENT_SOURCE_DIR}/msg/${pkg} -I std_msgs:/usr/share/std_msgs/msg
            -I geometry_msgs:/usr/share/geometry_msgs/msg -e /usr/share/gencpp
    DEPENDS ${src} /usr/share/gencpp/msg.h.template
    COMMENT "gencpp ${msg}")
  list(APPEND omnitopo_msg_headers ${out})
endforeach()
add_custom_target(omnitopo_ros_messages DEPENDS ${omnitopo_msg_headers})

add_library(omnitopo_ros STATIC
  bag_io.cpp
  conversions.cpp
  markers.cpp
  ros_edge.cpp
)
add_dependencies(omnitopo_ros omnitopo_ros_messages)
# ROS headers are third-party: included as system headers so that the project's warning flags do not apply.
target_include_directories(omnitopo_ros SYSTEM PUBLIC ${OMNITOPO_MSG_GEN} ${roscpp_INCLUDE_DIRS} ${rosbag_INCLUDE_DIRS})
target_link_libraries(omnitopo_ros PUBLIC omnitopo_harness omnitopo_planner ${roscpp_LIBRARIES} ${rosbag_LIBRARIES}
  nlohmann_json::nlohmann_json)
# ROS1's message headers use std::allocator<void>::rebind, which C++20 removed: the ROS code is C++17, and its
# public interface to C++20 code is ROS-free (harness/bag_files.h; the node's parts in app/ros).
set_target_properties(omnitopo_ros PROPERTIES CXX_STANDARD 17)
