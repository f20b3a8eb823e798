# solvers/trajectory: B-spline trajectory optimisation behind one interface, NLopt and Ipopt backends. Pure: no
# IO, no clock reads, no globals.
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(omnitopo_trajopt STATIC
  bspline.cpp
  ipopt_optimiser.cpp
  nlopt_optimiser.cpp
  optimiser.cpp
  spline_problem.cpp
)
target_link_libraries(omnitopo_trajopt PUBLIC omnitopo_core PRIVATE NLopt::nlopt PkgConfig::IPOPT)
