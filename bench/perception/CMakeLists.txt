# Perception benchmarks: pipeline and rendering timings (Google Benchmark), and the depth-quality figures.
find_package(OpenCV REQUIRED COMPONENTS imgcodecs imgproc)
find_package(CLI11 REQUIRED)
add_library(omnitopo_bench_perception_scenes STATIC rendered_scenes.cpp plane_fit.cpp)
target_link_libraries(omnitopo_bench_perception_scenes PUBLIC omnitopo_sim omnitopo_perception)
add_executable(bench_perception bench_perception.cpp)
target_link_libraries(bench_perception PRIVATE omnitopo_bench_perception_scenes ${OpenCV_LIBS} benchmark::benchmark)
add_executable(depth_quality depth_quality.cpp)
target_link_libraries(depth_quality PRIVATE omnitopo_bench_perception_scenes ${OpenCV_LIBS} CLI11::CLI11)
