find_package(OpenCV REQUIRED COMPONENTS imgcodecs)
add_executable(bench_perception bench_perception.cpp)
target_link_libraries(bench_perception PRIVATE omnitopo_perception ${OpenCV_LIBS} benchmark::benchmark)
target_compile_definitions(bench_perception PRIVATE OMNITOPO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
