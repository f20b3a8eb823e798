# Tests of the TSPLIB reader (app/tsplib).
add_executable(test_tsplib test_tsplib.cpp)
target_link_libraries(test_tsplib PRIVATE omnitopo_tsplib GTest::gtest_main)
gtest_discover_tests(test_tsplib TEST_PREFIX "tsplib.")
