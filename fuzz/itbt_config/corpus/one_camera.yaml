cameras:
  - cam_id: 0
    model: ocam
    poly: [3, -300.0, 0.0, 0.0011]
    inv_poly: [2, 471.2, 300.0]
    center: [240.0, 320.0]
    affine: [1.0, 0.0, 0.0]
    image_size: [480, 640]
    pose: [0.0, 0.0, 0.0, 0.1, 0.0, 0.0]
    max_fov: 190.0
