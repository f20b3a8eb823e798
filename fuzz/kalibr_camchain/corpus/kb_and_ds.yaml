cam0:
  camera_model: pinhole
  distortion_model: equidistant
  distortion_coeffs: [0.01, -0.002, 0.0003, -0.00001]
  intrinsics: [280.0, 280.5, 320.2, 239.8]
  resolution: [640, 480]
cam1:
  T_cn_cnm1:
  - [1, 0, 0, -0.1]
  - [0, 1, 0, 0]
  - [0, 0, 1, 0]
  - [0, 0, 0, 1]
  camera_model: ds
  distortion_model: none
  distortion_coeffs: []
  intrinsics: [-0.2, 0.58, 350.0, 350.0, 320.0, 240.0]
  resolution: [640, 480]
