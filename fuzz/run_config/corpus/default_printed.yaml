# omnitopo run config: every key with its value, [unit], {choices} and meaning. Every key is optional;
# a file sets only what differs from the defaults (omnitopo explore --config FILE).
# the simulation loop
sim:
  max_sim_time_s: 3600  # [s] the run stops here, finished or not
  physics_step_s: 0.01  # [s] the vehicle is moved and checked at this period
  progress_period_s: 1  # [s] progress.csv gets a row at this period
# the simulator's occupancy grid of the world
ground_truth:
  resolution: 0.1  # [m] cell edge
  margin: 1  # [m] grid around the bounds (beyond it, space is free)
  max_cells: 400000000  # a larger grid is refused
  point_radius: 0.1  # [m] a point-cloud map point marks the cells this near
# the simulated omnidirectional depth sensor
sensor:
  azimuth_step_deg: 2  # [deg] angular step in azimuth; must divide 360
  elevation_min_deg: -60  # [deg] lowest ray elevation (0: horizontal)
  elevation_max_deg: 60  # [deg] highest ray elevation
  elevation_step_deg: 2  # [deg] angular step in elevation
  d_max: 5  # [m] nothing beyond it is reported (the descriptor's d_max too)
  d_min: 0.1  # [m] closer returns are dropped
  rate_hz: 10  # [Hz] frames per second (each one planning iteration)
  noise: true  # false: exact ranges, no outliers, no dropouts
  range_noise_k: 0.011  # [1/m] range sigma = k r²
  outlier_fraction: 0.005  # rays that return a uniformly random range
  dropout_fraction: 0.02  # rays that return nothing
  odometry_noise: false  # perturb the reported pose (rays use the true one)
  odometry_sigma_m: 0.02  # [m] per axis, when odometry_noise
  odometry_sigma_yaw_deg: 0.5  # [deg] about z, when odometry_noise
# the vehicle's limits, one value for every part that needs them
vehicle:
  v_max: 2  # [m/s] never exceeded by a flown trajectory
  a_max: 2  # [m/s²] never exceeded by a flown trajectory
  radius: 0.15  # [m] the collision sphere and the certified clearance
# the topological explorer (--method topo)
explorer:
  reach_radius: 0.3  # [m] a target this near (horizontally) is visited
  correction_range: 5  # [m] node correction judges targets nearer than this
  correction_confirmations: 2  # consecutive Invalid verdicts before node correction acts
  correction_visits: true  # an Invalid target is visited where the vehicle comes to rest (false: removed)
  blocked_lookahead: 2  # [m] the follower stops for an obstacle this near ahead
  blocked_height: 0.4  # [m] height band of the blocked check and node correction
  blocked_confirmations: 2  # consecutive blocked frames before a stop (0: off)
  blocked_visit_margin: 0.5  # [m] a block this near the target on the final leg is a visit where the vehicle stops
  max_attempts: 3  # a target not reached after this many attempts is removed
  attempt_grace_s: 3  # [s] an attempt fails when the trajectory ended this long ago
  progress_timeout_s: 6  # [s] or when the vehicle came no nearer for this long
  visit_wait_frames: 3  # frames a visit waits for one without a near return
  visit_clearance: 0.5  # [m] a visit with returns nearer than this steps away (0: never)
  fly_through_nodes: true  # the follower flies through nodes its waypoints saw past
  local_motion: optimised  # {optimised, follower} the certified local planner, or the rest-to-rest segment follower
  # the topological graph
  graph:
    # the depth descriptor (paper eq. 1); d_max is the sensor's
    descriptor:
      sector_deg: 2  # [deg] θ: width of a fan sector; must divide 360
      height: 0.6  # [m] h: points with |z| < h/2 in the level frame are kept
      min_range: 0.01  # [m] points nearer than this horizontally have no bearing
      min_support: 2  # agreeing returns a sector's range needs (the k nearest within the support band)
      support_abs: 0.1  # [m] the support band's fixed part
      support_rel: 0.1  # the support band's part proportional to the range
    # frontier candidates (paper eqs. 2-3)
    frontier:
      phi_d_deg: 10  # [deg] φ_d: empty runs must be wider than this
      tau_d: 1  # [m] τ_d: depth jump between neighbouring sectors
      max_interval_deg: 60  # [deg] wider intervals are split
      heading_rule: off  # {off, drop_containing} the paper's heading filter (drop_containing) or none
      placement: clearance  # {clearance, midpoint} the paper's midpoint, or the midpoint moved into free space
      clearance: 0.4  # [m] placement clearance: distance to every obstacle arc
      min_distance: 0.8  # [m] placement clearance: nearer candidates are dropped
      step: 0.1  # [m] placement clearance: radial search step
      max_shift_deg: 16  # [deg] placement clearance: largest bearing shift
      merge_distance: 1.5  # [m] candidates of one scan nearer than this merge
    # sight lines against a descriptor
    visibility:
      rule: corridor  # {corridor, window} corridor of half-width w along the line, or the paper's angular window
      window_deg: 10  # [deg] Δθ of the window rule
      corridor_half_width: 0.25  # [m] w of the corridor rule
      target_check_half_width: 0.05  # [m] w of node correction's check: an obstacle on the line to the target
    min_node_spacing: 1  # [m] a candidate nearer than this to a node is dropped
    min_frontier_spacing: 2  # [m] and nearer than this to a frontier (GRAPH-11)
    redundancy_range: 0  # [m] the redundancy filter asks waypoints within this distance (0: d_max)
  # global target selection
  global:
    nearest_neighbour_first: true  # a directly joined frontier wins at once
    atsp_node_limit: 1000  # branch-and-bound nodes before the tour is taken as it is
  # the optimised motion's local planner
  local:
    # the sliding window filled from one frame
    grid:
      size_xy: 6  # [m] window side in x and y
      size_z: 2  # [m] window height
      resolution: 0.1  # [m] cell side
      bound_range_m: 0.5  # [m] the clearance bound is exact up to this distance
      min_support: 2  # points a cell's 3x3x3 neighbourhood needs to be an obstacle
      near_support_m2: 1  # [m²] and at range r at least this / r² of them (0: off)
    # the guide clipped to the window; RRT-Connect where it is blocked
    front_end:
      horizon_m: 2.5  # [m] the guide is cut after this much path length
      window_edge_m: 0.9  # [m] and where less than this is left ahead inside the window (room to brake)
      margin_m: 0.05  # [m] free means clearance ≥ vehicle radius + this
      escape_m: 0.3  # [m] a start free only without the margin is left this far
      goal_shift_m: 0.25  # [m] an end at rest moves this far to one with room
      goal_margin_m: 0.15  # [m] the margin an end at rest wants
      # RRT-Connect (OMPL) where a straight segment is blocked
      rrt:
        seed: 1  # sampler seed (> 0)
        max_iterations: 3000  # planner iterations (the deterministic bound)
        max_time_s: 0.05  # [s] safety bound on wall time
        range_m: 0.6  # [m] longest tree edge
        check_resolution_m: 0.05  # [m] motions are checked this often
    backend: nlopt  # {nlopt, ipopt} the trajectory optimiser
    # limits of one solve
    optimiser:
      max_iterations: 100  # NLopt: objective evaluations; Ipopt: iterations
      tolerance: 1e-04  # relative tolerance on the cost (NLopt), overall (Ipopt)
    # the optimiser's cost terms
    weights:
      smoothness: 1  # on the integral of |jerk|²
      guide: 2  # [1/m²] on the control points' distance to their references
      clearance: 200  # [1/m²] on the clearance below clearance_safe_m
      feasibility: 500  # penalty backends: on the constraint violations
    limit_fraction: 0.9  # the control polygon aims at this fraction of v_max and a_max
    cruise_fraction: 0.8  # the reference timing cruises at this fraction of v_max
    knot_interval_s: 0.3  # [s] B-spline knot interval the timing aims at
    clearance_safe_m: 0.45  # [m] soft clearance target of the optimiser
    clearance_hard_m: 0.3  # [m] hard clearance at the optimiser's samples (≥ radius)
    field_margin_m: 0.6  # [m] the distance field covers the path's box grown by this
    attempts: 3  # optimisations per call, each with 1.5x more time than the last
    follower_speed_fraction: 0.5  # speed of the Follower fallback, of v_max
    sample_dt: 0.01  # [s] certificate sampling step (≤ 0.01)
    keep_min_remaining_s: 1  # [s] the last plan is kept while this much is left
# the dense-grid baseline (--method dense)
dense:
  # the occupancy grid
  grid:
    resolution: 0.1  # [m] cell edge
    p_hit: 0.65  # inverse sensor model for the cell a return falls in
    p_miss: 0.35  # for a cell a ray passes through
    p_min: 0.12  # clamping, so that a cell can change its mind
    p_max: 0.9  # clamping above
    p_occupied: 0.8  # at or above: occupied
    p_free: 0.3  # at or below: free
    max_cells: 200000000  # a larger grid is refused
  # frontier clusters
  cluster:
    min_cells: 40  # smaller clusters are ignored
    max_radius_xy: 2  # [m] a cluster reaching farther from its centroid is split
  # viewpoints around a cluster
  viewpoint:
    r_min: 1  # [m] innermost ring
    r_max: 3  # [m] outermost ring
    r_step: 0.5  # [m] between rings
    angle_step_deg: 20  # [deg] between candidates on a ring
    sample_cells: 30  # cluster cells a candidate is scored on
    min_visible_fraction: 0.2  # of those it must see
  safety_margin: 0.1  # [m] added to the vehicle radius for where it may fly
  covered_fraction: 0.25  # re-plan when fewer of the target's cells are frontier
  blocked_confirmations: 2  # consecutive blocked frames before a re-plan
  blocked_lookahead_s: 2  # [s] how much of the trajectory ahead is checked
  atsp_node_limit: 1000  # as the topological planner's
  atsp_max_viewpoints: 30  # viewpoints the tour orders at most
  stranded_plans: 10  # plans from a hemmed-in start before it retreats
  retreat_radius_m: 2  # [m] a stranded plan starts from a column this near
  wake_min_new_m3: 2  # [m³] new volume before dormant clusters are tried again
