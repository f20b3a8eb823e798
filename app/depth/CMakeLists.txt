# app/depth: `omnitopo depth`: a rig's real images through the perception pipeline, written as a cloud (PCD, PLY)
# and a depth panorama (PNG). Image and file IO live here, not in perception/.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json REQUIRED)
add_library(omnitopo_depth_run STATIC
  cloud_files.cpp
  depth_run.cpp
)
target_link_libraries(omnitopo_depth_run PUBLIC omnitopo_explore omnitopo_perception ${OpenCV_LIBS}
  nlohmann_json::nlohmann_json)
