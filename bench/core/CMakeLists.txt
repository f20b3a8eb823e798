# bench_core: descriptor, frontier candidates and graph visits (run it from the release flavour).
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE omnitopo_core benchmark::benchmark)
