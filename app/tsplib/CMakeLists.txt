# app/tsplib: TSPLIB reader (EXPLICIT edge weights, every explicit EDGE_WEIGHT_FORMAT) -> atsp::CostMatrix.
add_library(omnitopo_tsplib STATIC tsplib.cpp)
target_link_libraries(omnitopo_tsplib PUBLIC omnitopo_atsp omnitopo_core)
