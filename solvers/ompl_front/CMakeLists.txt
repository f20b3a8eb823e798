# solvers/ompl_front: RRT-Connect (OMPL) for the local planner's front end. Pure: no IO, no globals of ours
# (OMPL's console level is set on each call); bounded by iterations.
find_package(ompl REQUIRED)
# OMPL_LIBRARIES also lists Boost's unversioned .so files, which Debian ships only in the -dev packages OMPL
# does not pull; libompl.so links them itself, so only the first entry (libompl) is needed.
list(GET OMPL_LIBRARIES 0 omnitopo_ompl_library)
add_library(omnitopo_ompl_front STATIC rrt_connect.cpp)
target_include_directories(omnitopo_ompl_front SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(omnitopo_ompl_front PUBLIC omnitopo_core PRIVATE ${omnitopo_ompl_library})
