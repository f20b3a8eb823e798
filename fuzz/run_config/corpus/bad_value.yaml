sim: {max_sim_time_s: -1}
