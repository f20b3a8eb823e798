# Tests of app/report (omnitopo_plot): PNGs are written, sized and coloured as asked; bad input is an Error.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_executable(report_tests
  line_plot_test.cpp
  ticks_test.cpp
  top_down_map_test.cpp
)
target_link_libraries(report_tests PRIVATE omnitopo_plot PkgConfig::CAIRO rapidcheck rapidcheck_gtest GTest::gtest_main)
gtest_discover_tests(report_tests TEST_PREFIX "report.")

# Sample figures (a fake 120 x 53 m tunnel, a 10 x 4 m corridor, coverage curves) to look at:
# omnitopo_plot_samples [DIR], default /tmp/omnitopo_plot_samples. ctest runs it into the build tree.
add_executable(omnitopo_plot_samples plot_samples.cpp)
target_link_libraries(omnitopo_plot_samples PRIVATE omnitopo_plot)
add_test(NAME report.samples COMMAND omnitopo_plot_samples ${CMAKE_CURRENT_BINARY_DIR}/samples)
