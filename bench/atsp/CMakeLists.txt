# bench_atsp: prints the ATSP table (TSPLIB: exact and heuristic; random instances: heuristic and solve()).
find_package(CLI11 REQUIRED)
add_executable(bench_atsp bench_atsp.cpp)
target_link_libraries(bench_atsp PRIVATE omnitopo_atsp omnitopo_tsplib CLI11::CLI11)
