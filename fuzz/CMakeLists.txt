# One libFuzzer target per entry point that takes outside bytes: fuzz/<name>/target.cpp with fuzz/<name>/corpus/.
# omnitopo_add_fuzzer(NAME LIBS...) builds fuzz_<NAME>; ci/fuzz.sh runs each from its corpus for a bounded time.
# The fuzz targets' own helpers are included from the source root ("property_tests/…", "fuzz/…").
include_directories(${PROJECT_SOURCE_DIR})
function(omnitopo_add_fuzzer name)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/target.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()
omnitopo_add_subdirectories()
