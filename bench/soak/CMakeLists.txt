find_package(CLI11 REQUIRED)
add_executable(soak soak.cpp)
target_link_libraries(soak PRIVATE omnitopo_bench CLI11::CLI11)
