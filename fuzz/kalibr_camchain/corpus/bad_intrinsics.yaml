cam0:
  camera_model: omni
  intrinsics: [2.0, 1100, 1100, 640]
