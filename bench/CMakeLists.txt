# Google Benchmark binaries, one subfolder per component. They print figures; nothing here asserts a time.
# The benchmarks' own helpers are included from the source root ("property_tests/…", "fuzz/…").
include_directories(${PROJECT_SOURCE_DIR})
find_package(benchmark REQUIRED)
add_compile_definitions(OMNITOPO_DATA_DIR="${OMNITOPO_DATA_DIR}")
omnitopo_add_subdirectories()
