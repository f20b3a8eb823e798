# sim: the simulator — worlds and their loaders, ground truth, depth sensor, rendered cameras, vehicle, coverage.
# The rendered cameras use perception/'s camera models and rigs: sim depends on perception, never the reverse.
find_package(yaml-cpp REQUIRED)
add_library(omnitopo_sim STATIC
  builtin_worlds.cpp
  camera_renderer.cpp
  coverage.cpp
  geometry.cpp
  ground_truth.cpp
  pcd.cpp
  sensor.cpp
  sim_state.cpp
  stl.cpp
  vehicle.cpp
  world.cpp
  world_generator.cpp
  world_source.cpp
  world_yaml.cpp
)
target_link_libraries(omnitopo_sim PUBLIC omnitopo_core omnitopo_perception PRIVATE yaml-cpp)
