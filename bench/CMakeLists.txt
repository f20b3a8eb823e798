# Google Benchmark binaries, one subfolder per component. They print figures; nothing here asserts a time.
find_package(benchmark REQUIRED)
add_compile_definitions(OMNITOPO_DATA_DIR="${OMNITOPO_DATA_DIR}")
omnitopo_add_subdirectories()
