# The fuzz target's run config: a coarse sensor and a 0.25 s run (checkpoints at 0.1, 0.2 and 0.3 s).
sim: {max_sim_time_s: 0.25}
sensor: {azimuth_step_deg: 6, elevation_step_deg: 6}
