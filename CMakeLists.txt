cmake_minimum_required(VERSION 3.25)
project(omnitopo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Contract policy: "abort" (tests, fuzz, debug) or "report" (flight builds: a violation throws
# omnitopo::ContractViolation, which the edge catches and reports).
set(OMNITOPO_CONTRACTS "abort" CACHE STRING "Contract violation policy: abort or report")
set_property(CACHE OMNITOPO_CONTRACTS PROPERTY STRINGS abort report)
# Checked builds run every type's checkInvariants() at the end of each mutation (O(size) each).
option(OMNITOPO_CHECKED "Check invariants after every mutation" ON)
option(OMNITOPO_WERROR "Treat warnings as errors" OFF)
option(OMNITOPO_TESTS "Build the property and example tests" ON)
option(OMNITOPO_BENCH "Build the Google Benchmark binaries" ON)
# Fuzz targets need clang (libFuzzer + ASan + UBSan): configure a separate build with CXX=clang++.
option(OMNITOPO_FUZZ "Build the libFuzzer targets (clang only)" OFF)
# The ROS1 node (app/ros), bag replay (`omnitopo replay`) and export (`explore --bag`) need Debian's ROS1 packages
# (ci/install_deps.sh installs them); OFF builds everything else. The fuzz flavour never builds ROS code.
option(OMNITOPO_ROS "Build the ROS1 node, bag replay and export (Debian's roscpp, librosbag, gencpp)" ON)
set(OMNITOPO_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data" CACHE PATH "The data folder (worlds, tsplib): the repository's data/")

if(NOT OMNITOPO_CONTRACTS MATCHES "^(abort|report)$")
  message(FATAL_ERROR "OMNITOPO_CONTRACTS must be abort or report, not '${OMNITOPO_CONTRACTS}'")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(OMNITOPO_WITH_ROS OFF)
if(OMNITOPO_ROS AND NOT OMNITOPO_FUZZ)
  # Python with catkin_pkg and genmsg is Debian's, not the first python3 on PATH.
  set(PYTHON_EXECUTABLE /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
  find_package(roscpp QUIET)
  if(roscpp_FOUND)
    find_package(rosbag QUIET)
  endif()
  set(ros_missing)
  if(NOT roscpp_FOUND)
    list(APPEND ros_missing "roscpp (libroscpp-dev)")
  endif()
  if(NOT rosbag_FOUND)
    list(APPEND ros_missing "rosbag (librosbag-dev)")
  endif()
  if(NOT EXISTS /usr/lib/gencpp/gen_cpp.py)
    list(APPEND ros_missing "gencpp (python3-gencpp)")
  endif()
  if(ros_missing)
    list(JOIN ros_missing ", " ros_missing)
    message(FATAL_ERROR "ROS1 not found: ${ros_missing}. Install Debian's packages with `sudo bash "
      "ci/install_deps.sh`, or configure with -DOMNITOPO_ROS=OFF to build without omnitopo_node, `omnitopo replay` "
      "and `omnitopo explore --bag`.")
  endif()
  set(OMNITOPO_WITH_ROS ON)
elseif(NOT OMNITOPO_FUZZ)
  message(STATUS "OMNITOPO_ROS=OFF: no omnitopo_node, `omnitopo replay` or `omnitopo explore --bag`")
endif()
include(cmake/subdirs.cmake)
include(cmake/targets.cmake)
include(cmake/install.cmake)

# The include root: sources and consumers alike write #include "omnitopo/core/descriptor.h". In this build,
# <build>/include/omnitopo/<folder> links to the source folder; the install copies the headers there.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include/omnitopo)
foreach(dir core planner solvers sim baselines harness app perception)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir} AND NOT EXISTS ${PROJECT_BINARY_DIR}/include/omnitopo/${dir})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${PROJECT_BINARY_DIR}/include/omnitopo/${dir} SYMBOLIC)
  endif()
endforeach()

# Our own targets' build settings, never a consumer's: linked PRIVATE into each by omnitopo_apply_options().
add_library(omnitopo_options INTERFACE)
target_compile_options(omnitopo_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${OMNITOPO_WERROR}>:-Werror>)
target_compile_definitions(omnitopo_options INTERFACE
  $<$<STREQUAL:${OMNITOPO_CONTRACTS},report>:OMNITOPO_CONTRACTS_REPORT=1>
  $<$<BOOL:${OMNITOPO_CHECKED}>:OMNITOPO_CHECKED=1>)
if(OMNITOPO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OMNITOPO_FUZZ needs clang: configure with CXX=clang++")
  endif()
  target_compile_options(omnitopo_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(omnitopo_options INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(core)
foreach(dir solvers planner perception sim baselines harness app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(OMNITOPO_TESTS AND NOT OMNITOPO_FUZZ)
  enable_testing()
  add_subdirectory(property_tests)
  # The consumer example is also built here, as one of ours, so an API change that breaks it fails the tests;
  # ci/package.sh builds it as a separate project against the installed package.
  add_executable(example_consumer examples/consumer/main.cpp)
  target_link_libraries(example_consumer PRIVATE omnitopo::planner)
  add_test(NAME examples.consumer COMMAND example_consumer)
endif()
if(OMNITOPO_BENCH AND NOT OMNITOPO_FUZZ)
  add_subdirectory(bench)
endif()
if(OMNITOPO_FUZZ)
  add_subdirectory(fuzz)
endif()

omnitopo_apply_options()
omnitopo_export_libraries()
