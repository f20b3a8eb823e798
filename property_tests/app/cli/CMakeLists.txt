# Tests of the `omnitopo` command-line tool: they run the built binary as a user would and read its output.
find_package(nlohmann_json REQUIRED)
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE OMNITOPO_EXE="$<TARGET_FILE:omnitopo>")
add_dependencies(test_cli omnitopo)
gtest_discover_tests(test_cli TEST_PREFIX "cli." PROPERTIES TIMEOUT 120)
