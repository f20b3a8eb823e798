# Local planner tests: grid and distance field, front end, certificate, trajectory pieces, the optimiser
# conformance suite (both backends) and the planner facade.
foreach(name local_grid front_end certificate trajectory_pieces optimiser_conformance local_planner local_success)
  add_executable(test_local_${name} test_${name}.cpp)
  target_link_libraries(test_local_${name} PRIVATE omnitopo_local rapidcheck rapidcheck_gtest GTest::gtest_main)
  gtest_discover_tests(test_local_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "RC_PARAMS=max_success=100")
endforeach()
