# perception/: camera models, calibration readers, virtual stereo, stereo matching, fused clouds. Pure like core/:
# no file IO, no clock, no logging, no globals (the callers read files and pass clocks in).
find_package(yaml-cpp REQUIRED)
# Debian's libopencv-dev (the metapackage: the component -dev packages alone ship no OpenCVConfig.cmake).
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
add_library(omnitopo_perception STATIC
  camera_model.cpp
  depth_pipeline.cpp
  disparity_depth.cpp
  double_sphere_model.cpp
  itbt_config.cpp
  kalibr_camchain.cpp
  kannala_brandt_model.cpp
  mei_model.cpp
  ocam_model.cpp
  pinhole_model.cpp
  radtan.cpp
  rig.cpp
  scaled_model.cpp
  sgbm_matcher.cpp
  virtual_pair.cpp
  yaml_fields.cpp
)
target_link_libraries(omnitopo_perception PUBLIC omnitopo_core ${OpenCV_LIBS} PRIVATE yaml-cpp)
target_include_directories(omnitopo_perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
