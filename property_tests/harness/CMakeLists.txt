# property_tests/harness: the edge to a vehicle, without ROS (pairing, decoding, watchdogs, the loop), then the
# ROS adapter (message md5sums) and the closed loop over ROS.
foreach(name supervisor odometry_buffer cloud_decoding exploration_loop)
  add_executable(test_harness_${name} test_${name}.cpp)
  target_link_libraries(test_harness_${name} PRIVATE omnitopo_harness rapidcheck rapidcheck_gtest GTest::gtest_main)
  gtest_discover_tests(test_harness_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "RC_PARAMS=max_success=300")
endforeach()

# The report contract policy (flight builds), tested without a second build: contract.cpp compiled with the
# report policy, linked ahead of omnitopo_core so that its contractFailed is the one the program uses.
add_library(omnitopo_contract_report OBJECT ${PROJECT_SOURCE_DIR}/core/contract.cpp)
target_compile_definitions(omnitopo_contract_report PRIVATE OMNITOPO_CONTRACTS_REPORT=1)
target_link_libraries(omnitopo_contract_report PRIVATE omnitopo_core)
add_executable(test_harness_flight_contracts test_flight_contracts.cpp $<TARGET_OBJECTS:omnitopo_contract_report>)
target_link_libraries(test_harness_flight_contracts PRIVATE omnitopo_harness GTest::gtest_main)
gtest_discover_tests(test_harness_flight_contracts DISCOVERY_TIMEOUT 60)

# The ROS adapter and the tests over ROS, when it is built (OMNITOPO_ROS).
if(NOT OMNITOPO_WITH_ROS)
  return()
endif()

# ROS1 message headers build as C++17 only.
add_executable(test_harness_ros_messages test_ros_messages.cpp)
target_link_libraries(test_harness_ros_messages PRIVATE omnitopo_ros GTest::gtest_main)
set_target_properties(test_harness_ros_messages PROPERTIES CXX_STANDARD 17)
gtest_discover_tests(test_harness_ros_messages DISCOVERY_TIMEOUT 60)

# The closed loop: roscore on 127.0.0.1 and a free port, fake_drone and omnitopo_node explore maze_6x6 on sim time
# at 4x the wall clock; prints latency, message counts, the node's CPU share and peak RSS, and the in-process run's
# coverage for comparison.
add_test(NAME closed_loop_maze_6x6
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop.py --node $<TARGET_FILE:omnitopo_node>
          --drone $<TARGET_FILE:fake_drone> --cli $<TARGET_FILE:omnitopo> --world ${OMNITOPO_DATA_DIR}/worlds/maze_6x6.yaml
          --rate-factor 4)
set_tests_properties(closed_loop_maze_6x6 PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)

# Export and replay: a simulated run written as a bag (read back by Debian's Python rosbag, without the project),
# replayed twice to the same report and to the run's own graph.
add_test(NAME bag_round_trip_maze_6x6
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bag_round_trip.py --cli $<TARGET_FILE:omnitopo>
          --world ${OMNITOPO_DATA_DIR}/worlds/maze_6x6.yaml --max-sim-time 60)
set_tests_properties(bag_round_trip_maze_6x6 PROPERTIES TIMEOUT 600)

# Every watchdog case end to end over ROS (fake_drone injects it; the setpoints must go to a hover at a measured
# position and stay), and a bad parameter stopping the node by name. At 2x and a 1 s (sim) odometry timeout, a
# loaded machine must stall the node for 0.5 s of wall clock to fire a watchdog before the injection (at 4x and
# 0.5 s it once did, within 125 ms).
add_test(NAME watchdogs_over_ros
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/watchdogs_over_ros.py --node $<TARGET_FILE:omnitopo_node>
          --drone $<TARGET_FILE:fake_drone> --world ${OMNITOPO_DATA_DIR}/worlds/maze_6x6.yaml --rate-factor 2
          --odometry-timeout 1.0)
set_tests_properties(watchdogs_over_ros PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
