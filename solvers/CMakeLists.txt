omnitopo_add_subdirectories()
# omnitopo::solvers: every solver library at once.
add_library(omnitopo_solvers INTERFACE)
target_link_libraries(omnitopo_solvers INTERFACE omnitopo_atsp omnitopo_trajopt omnitopo_ompl_front)
