bounds: {min: [0, 0, 0], max: [4, 4, 2]}
start: [1, 1, 1
colour: red
