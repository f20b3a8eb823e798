# A project of its own that uses an installed omnitopo: configure with
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<omnitopo's install prefix>
# Nothing here points into omnitopo's source tree.
cmake_minimum_required(VERSION 3.25)
project(omnitopo_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(omnitopo 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE omnitopo::planner)
