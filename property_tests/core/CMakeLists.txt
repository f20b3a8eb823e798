foreach(name descriptor packed_descriptor frontier visibility topo_graph openings contracts)
  add_executable(test_core_${name} test_${name}.cpp)
  target_link_libraries(test_core_${name} PRIVATE omnitopo_core rapidcheck rapidcheck_gtest GTest::gtest_main)
  # Hundreds of cases per property find the boundary bugs; the whole suite stays within seconds.
  gtest_discover_tests(test_core_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "RC_PARAMS=max_success=500")
endforeach()
