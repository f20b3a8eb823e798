# Google Benchmark binaries, one subfolder per component. They print figures; nothing here asserts a time.
find_package(benchmark REQUIRED)
add_compile_definitions(OMNITOPO_SHARED_DIR="${OMNITOPO_SHARED_DIR}")
omnitopo_add_subdirectories()
