# sim: the simulator — worlds and their loaders, ground truth, depth sensor, vehicle, coverage.
find_package(yaml-cpp REQUIRED)
add_library(omnitopo_sim STATIC
  builtin_worlds.cpp
  coverage.cpp
  geometry.cpp
  ground_truth.cpp
  pcd.cpp
  sensor.cpp
  stl.cpp
  vehicle.cpp
  world.cpp
  world_generator.cpp
  world_source.cpp
  world_yaml.cpp
)
target_link_libraries(omnitopo_sim PUBLIC omnitopo_core PRIVATE yaml-cpp)
