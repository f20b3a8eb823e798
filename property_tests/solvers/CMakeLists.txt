# Tests of solvers/atsp: one conformance suite for every solver, rapidcheck properties against a brute-force
# oracle, and the TSPLIB optima. RC_PARAMS raises rapidcheck's case count to hundreds per property.
add_executable(test_atsp test_atsp_conformance.cpp test_atsp_properties.cpp test_atsp_tsplib.cpp
  test_atsp_contracts.cpp test_atsp_local_search.cpp test_atsp_families.cpp)
target_link_libraries(test_atsp PRIVATE omnitopo_atsp omnitopo_tsplib rapidcheck rapidcheck_gtest GTest::gtest_main)
gtest_discover_tests(test_atsp TEST_PREFIX "atsp." PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=300")
