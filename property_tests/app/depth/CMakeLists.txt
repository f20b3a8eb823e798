# Tests of app/depth (`omnitopo depth`): the cloud files, the panorama, a run on the real ITBT frames.
add_executable(test_depth_run test_depth_run.cpp)
target_link_libraries(test_depth_run PRIVATE omnitopo_depth_run omnitopo_sim GTest::gtest_main)
target_compile_definitions(test_depth_run PRIVATE OMNITOPO_EXE="$<TARGET_FILE:omnitopo>")
add_dependencies(test_depth_run omnitopo)
gtest_discover_tests(test_depth_run TEST_PREFIX "depth." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
