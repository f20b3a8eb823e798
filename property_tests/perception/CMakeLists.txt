# Tests of perception/: camera models, calibration readers, virtual stereo, depth. The real calibrations and
# images are read from the repository's data/fisheye.
add_compile_definitions(OMNITOPO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
find_package(OpenCV REQUIRED COMPONENTS imgcodecs features2d)
foreach(name camera_models calibration virtual_stereo)
  add_executable(test_perception_${name} test_${name}.cpp)
  target_link_libraries(test_perception_${name} PRIVATE omnitopo_perception ${OpenCV_LIBS} rapidcheck rapidcheck_gtest
                        GTest::gtest_main)
  gtest_discover_tests(test_perception_${name} TEST_PREFIX "perception." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
                       ENVIRONMENT "RC_PARAMS=max_success=300")
endforeach()
