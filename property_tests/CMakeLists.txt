# Tests mirror the source tree: property_tests/core, property_tests/solvers, ... each with its CMakeLists.txt.
# The tests' own helpers are included from the source root ("property_tests/…", "fuzz/…").
include_directories(${PROJECT_SOURCE_DIR})
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)
# The data folder (worlds, tsplib) as the tests see it.
add_compile_definitions(OMNITOPO_DATA_DIR="${OMNITOPO_DATA_DIR}")
omnitopo_add_subdirectories()
