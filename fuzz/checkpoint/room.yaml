# The fuzz target's world: a small room with one box, so that a resumed step is cheap.
name: fuzz_room
bounds: {min: [0, 0, 0], max: [5, 4, 2]}
start: [1.0, 2.0, 1.0]
obstacles:
  - box: {min: [2.5, 1.5, 0], max: [3.0, 2.5, 2]}
