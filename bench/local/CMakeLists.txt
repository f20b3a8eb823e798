# bench_local: the local planner on sensor frames of the built-in worlds, both backends (release flavour).
add_executable(bench_local bench_local.cpp)
target_link_libraries(bench_local PRIVATE omnitopo_local omnitopo_sim benchmark::benchmark)
