sensor:
  d_max: 5
explorer:
  ? {a: 1}
  : 2
