name: mapped
bounds:
  min: [-5.0, -5.0, 0.0]
  max: [5.0, 5.0, 2.0]
start: [0.0, 0.0, 1.0]
map:
  file: cloud.pcd
  scale: 0.5
  transform: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
