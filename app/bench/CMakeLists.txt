# app/bench: one run of either method (shared by `omnitopo explore` and `omnitopo bench`), the dense
# baseline's report, and the benchmark runner with its tables and plots.
find_package(nlohmann_json REQUIRED)
add_library(omnitopo_bench STATIC
  bench.cpp
  bench_tables.cpp
  dense_report.cpp
  method_run.cpp
)
target_link_libraries(omnitopo_bench PUBLIC omnitopo_explore omnitopo_dense omnitopo_sim omnitopo_plot
  nlohmann_json::nlohmann_json)
