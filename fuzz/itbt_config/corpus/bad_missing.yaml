cameras:
  - cam_id: 1
    model: ocam
    poly: [2, -300.0]
