# omnitopo world, format version 1
name: seed
bounds: {min: [0.0, 0.0, 0.0], max: [6.0, 4.0, 2.0]}
start: [1.0, 1.0, 1.0]
obstacles:
  - box: {min: [3.0, 0.0, -0.5], max: [3.2, 3.0, 3.0]}
  - cylinder: {center: [4.5, 2.0], radius: 0.3, z: [-1.0, 3.0]}
