# Tests of sim: loaders, ground truth, sensor, rendered cameras, coverage, vehicle, built-in and generated worlds.
add_executable(sim_tests
  builtin_worlds_test.cpp
  camera_renderer_test.cpp
  coverage_test.cpp
  ground_truth_test.cpp
  map_readers_test.cpp
  reachable_oracle_test.cpp
  sensor_test.cpp
  vehicle_test.cpp
  world_generator_test.cpp
  world_yaml_test.cpp
)
target_link_libraries(sim_tests PRIVATE omnitopo_sim rapidcheck rapidcheck_gtest GTest::gtest_main)
gtest_discover_tests(sim_tests TEST_PREFIX "sim." DISCOVERY_TIMEOUT 60)
