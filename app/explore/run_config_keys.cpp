// Every key of a run config, declared once: the member it sets, its unit and what it means (config_tree.h). The
// YAML nests as the structs nest; members derived from others (the descriptor's d_max from the sensor's, the
// seeds from --seed, the flight bounds from the world) are no keys.

#include "omnitopo/app/explore/config_tree.h"
#include "omnitopo/app/explore/run_config.h"

namespace omnitopo::explore::config {

namespace {

using planner::ExplorerConfig;
using planner::LocalPlannerConfig;

void declareDescriptor(Group<DescriptorConfig>& g) {
  g.key("sector_deg", &DescriptorConfig::sector_deg, "deg", "θ: width of a fan sector; must divide 360")
      .key("height", &DescriptorConfig::height, "m", "h: points with |z| < h/2 in the level frame are kept")
      .key("min_range", &DescriptorConfig::min_range, "m", "points nearer than this horizontally have no bearing")
      .key("min_support", &DescriptorConfig::min_support, "",
           "agreeing returns a sector's range needs (the k nearest within the support band)")
      .key("support_abs", &DescriptorConfig::support_abs, "m", "the support band's fixed part")
      .key("support_rel", &DescriptorConfig::support_rel, "", "the support band's part proportional to the range");
}

void declareFrontier(Group<FrontierConfig>& g) {
  g.key("phi_d_deg", &FrontierConfig::phi_d_deg, "deg", "φ_d: empty runs must be wider than this")
      .key("tau_d", &FrontierConfig::tau_d, "m", "τ_d: depth jump between neighbouring sectors")
      .key("max_interval_deg", &FrontierConfig::max_interval_deg, "deg", "wider intervals are split")
      .choice("heading_rule", &FrontierConfig::heading_rule,
              {{"off", HeadingRule::Off}, {"drop_containing", HeadingRule::DropContaining}},
              "the paper's heading filter (drop_containing) or none")
      .choice("placement", &FrontierConfig::placement,
              {{"clearance", Placement::Clearance}, {"midpoint", Placement::Midpoint}},
              "the paper's midpoint, or the midpoint moved into free space")
      .key("clearance", &FrontierConfig::clearance, "m", "placement clearance: distance to every obstacle arc")
      .key("min_distance", &FrontierConfig::min_distance, "m", "placement clearance: nearer candidates are dropped")
      .key("step", &FrontierConfig::step, "m", "placement clearance: radial search step")
      .key("max_shift_deg", &FrontierConfig::max_shift_deg, "deg", "placement clearance: largest bearing shift")
      .key("merge_distance", &FrontierConfig::merge_distance, "m", "candidates of one scan nearer than this merge");
}

void declareVisibility(Group<VisibilityConfig>& g) {
  g.choice("rule", &VisibilityConfig::rule, {{"corridor", SightRule::Corridor}, {"window", SightRule::Window}},
           "corridor of half-width w along the line, or the paper's angular window")
      .key("window_deg", &VisibilityConfig::window_deg, "deg", "Δθ of the window rule")
      .key("corridor_half_width", &VisibilityConfig::corridor_half_width, "m", "w of the corridor rule")
      .key("target_check_half_width", &VisibilityConfig::target_check_half_width, "m",
           "w of node correction's check: an obstacle on the line to the target");
}

void declareOpenings(Group<OpeningConfig>& g) {
  g.key("enabled", &OpeningConfig::enabled, "", "look for unseen openings before finishing (off: the paper's end)")
      .key("margin", &OpeningConfig::margin, "m", "probes lie this far beyond an open border")
      .key("depth", &OpeningConfig::depth, "m", "and so must the point this much further out (not a sliver)")
      .key("shell", &OpeningConfig::shell, "m",
           "a probe this near behind another waypoint's return counts as seen (< margin)")
      .key("min_jump", &OpeningConfig::min_jump, "m", "depth jumps larger than this cast a shadow (≥ 2 x margin)")
      .key("clearance", &OpeningConfig::clearance, "m", "a frontier made for an opening keeps this from returns")
      .key("aim_beyond", &OpeningConfig::aim_beyond, "m", "it is placed toward a point this far beyond the probe");
}

void declareGraph(Group<GraphConfig>& g) {
  g.group("descriptor", &GraphConfig::descriptor, "the depth descriptor (paper eq. 1); d_max is the sensor's",
          declareDescriptor)
      .group("frontier", &GraphConfig::frontier, "frontier candidates (paper eqs. 2-3)", declareFrontier)
      .group("visibility", &GraphConfig::visibility, "sight lines against a descriptor", declareVisibility)
      .key("min_node_spacing", &GraphConfig::min_node_spacing, "m", "a candidate nearer than this to a node is dropped")
      .key("min_frontier_spacing", &GraphConfig::min_frontier_spacing, "m",
           "and nearer than this to a frontier (GRAPH-11)")
      .key("redundancy_range", &GraphConfig::redundancy_range, "m",
           "the redundancy filter asks waypoints within this distance (0: d_max)")
      .group("openings", &GraphConfig::openings, "what must be seen before exploration ends (OPEN-1 .. OPEN-4)",
             declareOpenings);
}

void declareGlobal(Group<planner::GlobalPlannerConfig>& g) {
  using C = planner::GlobalPlannerConfig;
  g.key("nearest_neighbour_first", &C::nearest_neighbour_first, "", "a directly joined frontier wins at once")
      .key("atsp_node_limit", &C::atsp_node_limit, "", "branch-and-bound nodes before the tour is taken as it is");
}

void declareRrt(Group<ompl_front::RrtConfig>& g) {
  using C = ompl_front::RrtConfig;
  g.key("seed", &C::seed, "", "sampler seed (> 0)")
      .key("max_iterations", &C::max_iterations, "", "planner iterations (the deterministic bound)")
      .key("max_time_s", &C::max_time_s, "s", "safety bound on wall time")
      .key("range_m", &C::range_m, "m", "longest tree edge")
      .key("check_resolution_m", &C::check_resolution_m, "m", "motions are checked this often");
}

void declareLocal(Group<LocalPlannerConfig>& g) {
  using C = LocalPlannerConfig;
  g.group("grid", &C::grid, "the sliding window filled from one frame",
          [](Group<planner::LocalGridConfig>& w) {
            using W = planner::LocalGridConfig;
            w.key("size_xy", &W::size_xy, "m", "window side in x and y")
                .key("size_z", &W::size_z, "m", "window height")
                .key("resolution", &W::resolution, "m", "cell side")
                .key("bound_range_m", &W::bound_range_m, "m", "the clearance bound is exact up to this distance")
                .key("min_support", &W::min_support, "", "points a cell's 3x3x3 neighbourhood needs to be an obstacle")
                .key("near_support_m2", &W::near_support_m2, "m²",
                     "and at range r at least this / r² of them (0: off)");
          },
          {"local_grid"})
      .group("front_end", &C::front_end, "the guide clipped to the window; RRT-Connect where it is blocked",
             [](Group<planner::FrontEndConfig>& f) {
               using F = planner::FrontEndConfig;
               f.key("horizon_m", &F::horizon_m, "m", "the guide is cut after this much path length")
                   .key("window_edge_m", &F::window_edge_m, "m",
                        "and where less than this is left ahead inside the window (room to brake)")
                   .key("margin_m", &F::margin_m, "m", "free means clearance ≥ vehicle radius + this")
                   .key("escape_m", &F::escape_m, "m", "a start free only without the margin is left this far")
                   .key("goal_shift_m", &F::goal_shift_m, "m", "an end at rest moves this far to one with room")
                   .key("goal_margin_m", &F::goal_margin_m, "m", "the margin an end at rest wants")
                   .group("rrt", &F::rrt, "RRT-Connect (OMPL) where a straight segment is blocked", declareRrt);
             })
      .choice("backend", &C::backend, {{"nlopt", trajopt::Backend::NLopt}, {"ipopt", trajopt::Backend::Ipopt}},
              "the trajectory optimiser")
      .group("optimiser", &C::optimiser, "limits of one solve",
             [](Group<trajopt::OptimiserOptions>& o) {
               using O = trajopt::OptimiserOptions;
               o.key("max_iterations", &O::max_iterations, "", "NLopt: objective evaluations; Ipopt: iterations")
                   .key("tolerance", &O::tolerance, "", "relative tolerance on the cost (NLopt), overall (Ipopt)")
                   .key("max_seconds", &O::max_seconds, "s",
                        "time budget of one solve, NLopt wall clock, Ipopt CPU time (0: none; runs are then bit "
                        "for bit)");
             })
      .group("weights", &C::weights, "the optimiser's cost terms",
             [](Group<trajopt::Weights>& w) {
               using W = trajopt::Weights;
               w.key("smoothness", &W::smoothness, "", "on the integral of |jerk|²")
                   .key("guide", &W::guide, "1/m²", "on the control points' distance to their references")
                   .key("clearance", &W::clearance, "1/m²", "on the clearance below clearance_safe_m")
                   .key("feasibility", &W::feasibility, "", "penalty backends: on the constraint violations");
             })
      .key("limit_fraction", &C::limit_fraction, "", "the control polygon aims at this fraction of v_max and a_max")
      .key("cruise_fraction", &C::cruise_fraction, "", "the reference timing cruises at this fraction of v_max")
      .key("knot_interval_s", &C::knot_interval_s, "s", "B-spline knot interval the timing aims at")
      .key("clearance_safe_m", &C::clearance_safe_m, "m", "soft clearance target of the optimiser")
      .key("clearance_hard_m", &C::clearance_hard_m, "m", "hard clearance at the optimiser's samples (≥ radius)")
      .key("field_margin_m", &C::field_margin_m, "m", "the distance field covers the path's box grown by this")
      .key("attempts", &C::attempts, "", "optimisations per call, each with 1.5x more time than the last")
      .key("follower_speed_fraction", &C::follower_speed_fraction, "", "speed of the Follower fallback, of v_max")
      .key("sample_dt", &C::sample_dt, "s", "certificate sampling step (≤ 0.01)")
      .key("keep_min_remaining_s", &C::keep_min_remaining_s, "s", "the last plan is kept while this much is left");
}

void declareExplorer(Group<ExplorerConfig>& g) {
  using C = ExplorerConfig;
  g.key("reach_radius", &C::reach_radius, "m", "a target this near (horizontally) is visited")
      .key("correction_range", &C::correction_range, "m", "node correction judges targets nearer than this")
      .key("correction_confirmations", &C::correction_confirmations, "",
           "consecutive Invalid verdicts before node correction acts")
      .key("correction_visits", &C::correction_visits, "",
           "an Invalid target is visited where the vehicle comes to rest (false: removed)")
      .key("blocked_lookahead", &C::blocked_lookahead, "m", "the follower stops for an obstacle this near ahead")
      .key("blocked_height", &C::blocked_height, "m", "height band of the blocked check and node correction")
      .key("blocked_confirmations", &C::blocked_confirmations, "", "consecutive blocked frames before a stop (0: off)")
      .key("blocked_visit_margin", &C::blocked_visit_margin, "m",
           "a block this near the target on the final leg is a visit where the vehicle stops")
      .key("max_attempts", &C::max_attempts, "", "a target not reached after this many attempts is removed")
      .key("attempt_grace_s", &C::attempt_grace_s, "s", "an attempt fails when the trajectory ended this long ago")
      .key("progress_timeout_s", &C::progress_timeout_s, "s", "or when the vehicle came no nearer for this long")
      .key("visit_wait_frames", &C::visit_wait_frames, "", "frames a visit waits for one without a near return")
      .key("visit_clearance", &C::visit_clearance, "m", "a visit with returns nearer than this steps away (0: never)")
      .key("fly_through_nodes", &C::fly_through_nodes, "", "the follower flies through nodes its waypoints saw past")
      .choice("local_motion", &C::local_motion,
              {{"optimised", planner::LocalMotion::Optimised}, {"follower", planner::LocalMotion::Follower}},
              "the certified local planner, or the rest-to-rest segment follower")
      .group("graph", &C::graph, "the topological graph", declareGraph)
      .group("global", &C::global, "global target selection", declareGlobal)
      .group("local", &C::local, "the optimised motion's local planner", declareLocal, {"local_planner"});
}

void declareDense(Group<dense::DenseConfig>& g) {
  using C = dense::DenseConfig;
  g.group("grid", &C::grid, "the occupancy grid",
          [](Group<dense::GridConfig>& o) {
            using O = dense::GridConfig;
            o.key("resolution", &O::resolution, "m", "cell edge")
                .key("p_hit", &O::p_hit, "", "inverse sensor model for the cell a return falls in")
                .key("p_miss", &O::p_miss, "", "for a cell a ray passes through")
                .key("p_min", &O::p_min, "", "clamping, so that a cell can change its mind")
                .key("p_max", &O::p_max, "", "clamping above")
                .key("p_occupied", &O::p_occupied, "", "at or above: occupied")
                .key("p_free", &O::p_free, "", "at or below: free")
                .key("max_cells", &O::max_cells, "", "a larger grid is refused");
          })
      .group("cluster", &C::cluster, "frontier clusters",
             [](Group<dense::ClusterConfig>& c) {
               using K = dense::ClusterConfig;
               c.key("min_cells", &K::min_cells, "", "smaller clusters are ignored")
                   .key("max_radius_xy", &K::max_radius_xy, "m",
                        "a cluster reaching farther from its centroid is split");
             })
      .group("viewpoint", &C::viewpoint, "viewpoints around a cluster",
             [](Group<dense::ViewpointConfig>& v) {
               using V = dense::ViewpointConfig;
               v.key("r_min", &V::r_min, "m", "innermost ring")
                   .key("r_max", &V::r_max, "m", "outermost ring")
                   .key("r_step", &V::r_step, "m", "between rings")
                   .key("angle_step_deg", &V::angle_step_deg, "deg", "between candidates on a ring")
                   .key("sample_cells", &V::sample_cells, "", "cluster cells a candidate is scored on")
                   .key("min_visible_fraction", &V::min_visible_fraction, "", "of those it must see");
             })
      .key("safety_margin", &C::safety_margin, "m", "added to the vehicle radius for where it may fly")
      .key("covered_fraction", &C::covered_fraction, "", "re-plan when fewer of the target's cells are frontier")
      .key("blocked_confirmations", &C::blocked_confirmations, "", "consecutive blocked frames before a re-plan")
      .key("blocked_lookahead_s", &C::blocked_lookahead_s, "s", "how much of the trajectory ahead is checked")
      .key("atsp_node_limit", &C::atsp_node_limit, "", "as the topological planner's")
      .key("atsp_max_viewpoints", &C::atsp_max_viewpoints, "", "viewpoints the tour orders at most")
      .key("stranded_plans", &C::stranded_plans, "", "plans from a hemmed-in start before it retreats")
      .key("retreat_radius_m", &C::retreat_radius_m, "m", "a stranded plan starts from a column this near")
      .key("wake_min_new_m3", &C::wake_min_new_m3, "m³", "new volume before dormant clusters are tried again");
}

void declareStereo(Group<StereoDepthConfig>& g) {
  using St = StereoDepthConfig;
  g.key("rig", &St::rig, "", "calibration file (Kalibr camchain or ITBT config); empty: the data folder's OmniNxt")
      .key("max_fov_deg", &St::max_fov_deg, "deg", "full field of view of a Kalibr camera")
      .key("render_scale", &St::render_scale, "", "render at this fraction of the calibrated resolution")
      .key("opencv_threads", &St::opencv_threads, "", "OpenCV's threads (SGBM 3-way's stripes follow it)")
      .group("render", &St::render, "the rendered fisheye images",
             [](Group<sim::CameraRenderConfig>& r) {
               using R = sim::CameraRenderConfig;
               r.key("max_range", &R::max_range, "m", "a ray that hits nothing closer sees the far grey")
                   .key("textureless_fraction", &R::textureless_fraction, "", "probability that a patch has no texture")
                   .key("patch_size", &R::patch_size, "m", "edge of the square patches a surface is split into")
                   .key("exposure_spread", &R::exposure_spread, "", "camera gains are drawn in [1 - s, 1 + s]")
                   .key("offset_spread", &R::offset_spread, "", "camera offsets are drawn in [-s, s] grey levels")
                   .key("noise_sigma", &R::noise_sigma, "", "per-pixel Gaussian noise, grey levels");
             })
      .group("pipeline", &St::pipeline, "the depth pipeline",
             [](Group<perception::DepthPipelineConfig>& p) {
               using P = perception::DepthPipelineConfig;
               p.key("max_disparities", &P::max_disparities, "", "most disparities searched (a multiple of 16)")
                   .group("confidence", &P::confidence, "which matched pixels become points",
                          [](Group<perception::ConfidenceConfig>& c) {
                            using C = perception::ConfidenceConfig;
                            c.key("min_range", &C::min_range, "m",
                                  "nearer points are dropped (and set the disparities)")
                                .key("min_texture", &C::min_texture, "",
                                     "mean |gradient| a pixel's block needs, camera grey levels")
                                .key("point_step", &C::point_step, "", "keep every step-th pixel along u and v");
                          });
             })
      .group("sgbm", &St::sgbm, "OpenCV's StereoSGBM (its disparity count is the pipeline's)",
             [](Group<perception::SgbmConfig>& m) {
               using M = perception::SgbmConfig;
               m.key("block_size", &M::block_size, "", "odd, 3 to 11")
                   .key("uniqueness_ratio", &M::uniqueness_ratio, "", "percent margin of the best cost");
             });
}

Node build() {
  Node root{"", "", "", {}, {}, {}, {}, {}, {}, {}};
  root.enter = [](void* p) { return p; };
  Group<RunConfig> g(root);
  g.group("sim", &RunConfig::sim, "the simulation loop",
          [](Group<SimConfig>& s) {
            s.key("max_sim_time_s", &SimConfig::max_sim_time_s, "s", "the run stops here, finished or not")
                .key("physics_step_s", &SimConfig::physics_step_s, "s",
                     "the vehicle is moved and checked at this period")
                .key("progress_period_s", &SimConfig::progress_period_s, "s", "progress.csv gets a row at this period");
          })
      .group("ground_truth", &RunConfig::ground_truth, "the simulator's occupancy grid of the world",
             [](Group<sim::GroundTruthConfig>& s) {
               using G = sim::GroundTruthConfig;
               s.key("resolution", &G::resolution, "m", "cell edge")
                   .key("margin", &G::margin, "m", "grid around the bounds (beyond it, space is free)")
                   .key("max_cells", &G::max_cells, "", "a larger grid is refused")
                   .key("point_radius", &G::point_radius, "m", "a point-cloud map point marks the cells this near");
             })
      .group("sensor", &RunConfig::sensor, "the simulated omnidirectional depth sensor",
             [](Group<sim::SensorConfig>& s) {
               using S = sim::SensorConfig;
               s.key("azimuth_step_deg", &S::azimuth_step_deg, "deg", "angular step in azimuth; must divide 360")
                   .key("elevation_min_deg", &S::elevation_min_deg, "deg", "lowest ray elevation (0: horizontal)")
                   .key("elevation_max_deg", &S::elevation_max_deg, "deg", "highest ray elevation")
                   .key("elevation_step_deg", &S::elevation_step_deg, "deg", "angular step in elevation")
                   .key("d_max", &S::d_max, "m", "nothing beyond it is reported (the descriptor's d_max too)")
                   .key("d_min", &S::d_min, "m", "closer returns are dropped")
                   .key("rate_hz", &S::rate_hz, "Hz", "frames per second (each one planning iteration)")
                   .key("noise", &S::noise, "", "false: exact ranges, no outliers, no dropouts")
                   .key("range_noise_k", &S::range_noise_k, "1/m", "range sigma = k r²")
                   .key("outlier_fraction", &S::outlier_fraction, "", "rays that return a uniformly random range")
                   .key("dropout_fraction", &S::dropout_fraction, "", "rays that return nothing")
                   .key("odometry_noise", &S::odometry_noise, "", "perturb the reported pose (rays use the true one)")
                   .key("odometry_sigma_m", &S::odometry_sigma_m, "m", "per axis, when odometry_noise")
                   .key("odometry_sigma_yaw_deg", &S::odometry_sigma_yaw_deg, "deg", "about z, when odometry_noise");
             })
      .group("vehicle", &RunConfig::vehicle, "the vehicle's limits, one value for every part that needs them",
             [](Group<planner::VehicleLimits>& v) {
               using V = planner::VehicleLimits;
               v.key("v_max", &V::v_max, "m/s", "never exceeded by a flown trajectory")
                   .key("a_max", &V::a_max, "m/s²", "never exceeded by a flown trajectory")
                   .key("radius", &V::radius, "m", "the collision sphere and the certified clearance");
             })
      .group("explorer", &RunConfig::explorer, "the topological explorer (--method topo)", declareExplorer)
      .group("dense", &RunConfig::dense, "the dense-grid baseline (--method dense)", declareDense)
      .group("depth", &RunConfig::depth, "where the planner's depth comes from (--depth)", [](Group<DepthConfig>& d) {
        d.choice("source", &DepthConfig::source, {{"raycast", DepthKind::Raycast}, {"stereo", DepthKind::Stereo}},
                 "ray-cast with range noise, or stereo on rendered fisheye images")
            .group("stereo", &DepthConfig::stereo, "the stereo source", declareStereo);
      });
  return root;
}

}  // namespace

const Node& runConfigTree() {
  static const Node tree = build();
  return tree;
}

}  // namespace omnitopo::explore::config
