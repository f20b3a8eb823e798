explorer: &a
  reach_radius: 0.3
sensor:
  *a : 3
