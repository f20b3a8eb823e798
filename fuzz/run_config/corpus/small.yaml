vehicle: {v_max: 1.5, a_max: 1.0}
sensor:
  rate_hz: 2
  outlier_fraction: 0.05
explorer:
  graph: {redundancy_range: 3.0}
