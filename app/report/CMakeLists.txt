# app/report/: PNG figures for run reports and benchmarks (line charts, top-down maps), drawn with cairo.
# Depends on omnitopo_core only: callers fill its plain input structs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(omnitopo_plot STATIC
  canvas.cpp
  colour.cpp
  line_plot.cpp
  ticks.cpp
  top_down_map.cpp
)
target_link_libraries(omnitopo_plot PUBLIC omnitopo_core PRIVATE PkgConfig::CAIRO)
