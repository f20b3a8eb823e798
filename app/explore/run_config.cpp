#include "app/explore/run_config.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace omnitopo::explore {

Status SimConfig::validate() const {
  if (!(std::isfinite(max_sim_time_s) && max_sim_time_s > 0.0)) return Error{"must be positive", "sim.max_sim_time_s"};
  if (!(std::isfinite(physics_step_s) && physics_step_s > 0.0 && physics_step_s <= 0.1))
    return Error{"must be in (0, 0.1] seconds", "sim.physics_step_s"};
  if (!(std::isfinite(progress_period_s) && progress_period_s > 0.0))
    return Error{"must be positive", "sim.progress_period_s"};
  return Ok{};
}

void RunConfig::setSeed(std::uint64_t seed) {
  sensor.seed = seed;
  explorer.global.seed = seed;
  dense.seed = seed;
}

Status RunConfig::validate() const {
  if (Status s = sim.validate(); !s) return s;
  if (Status s = ground_truth.validate(); !s) return s;
  if (Status s = sensor.validate(); !s) return s;
  if (Status s = vehicle.validate(); !s) return s;
  if (Status s = explorer.validate(); !s) return s;
  if (Status s = dense.validate(); !s) return s;
  if (explorer.graph.descriptor.d_max != sensor.d_max)
    return Error{"descriptor d_max " + std::to_string(explorer.graph.descriptor.d_max) + " differs from the sensor's " +
                     std::to_string(sensor.d_max) + " (set sensor.d_max only)",
                 "descriptor.d_max"};
  if (sim.physics_step_s > sensor.periodS()) return Error{"must not exceed the sensor period", "sim.physics_step_s"};
  if (explorer.local.grid.vehicle_radius != vehicle.radius)
    return Error{"the local planner's vehicle radius " + std::to_string(explorer.local.grid.vehicle_radius) +
                     " differs from the vehicle's " + std::to_string(vehicle.radius),
                 "vehicle.radius"};
  return Ok{};
}

RunConfig defaultRunConfig() {
  RunConfig c;
  // Point-cloud maps (darpa_tunnel.pcd) are sparse surfaces: one cell per point leaves holes the coverage
  // flood fill leaks through (1578 of 1680 m³ "reachable" instead of the tunnel's 329 m³). Each point marks
  // the cells within 0.1 m instead; primitives and meshes are unaffected.
  c.ground_truth.point_radius = 0.1;
  return c;
}

namespace {

// Reads one section strictly: every key must be known; values must convert.
class Section {
 public:
  Section(const YAML::Node& node, std::string name, std::string source)
      : node_(node), name_(std::move(name)), source_(std::move(source)) {}

  template <class T>
  Section& field(const std::string& key, T& value) {
    known_[key] = true;
    const YAML::Node v = node_[key];
    if (!v) return *this;
    if (!error_) {
      try {
        value = v.as<T>();
      } catch (const YAML::Exception&) {
        error_ = Error{"cannot read '" + v.Scalar() + "' as the type this key needs", where(v.Mark(), key)};
      }
    }
    return *this;
  }
  Section& choice(const std::string& key, const std::map<std::string, std::function<void()>>& options) {
    known_[key] = true;
    const YAML::Node v = node_[key];
    if (!v || error_) return *this;
    const std::string s = v.IsScalar() ? v.Scalar() : "";
    const auto it = options.find(s);
    if (it == options.end()) {
      std::string list;
      for (const auto& [k, f] : options) list += (list.empty() ? "" : ", ") + k;
      error_ = Error{"'" + s + "' is not one of: " + list, where(v.Mark(), key)};
    } else {
      it->second();
    }
    return *this;
  }
  std::optional<Error> finish() {
    if (error_) return error_;
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!known_.count(key)) return Error{"unknown key '" + key + "'", where(kv.first.Mark(), key)};
    }
    return std::nullopt;
  }

 private:
  std::string where(const YAML::Mark& m, const std::string& key) const {
    return source_ + ":" + std::to_string(m.line + 1) + ": " + name_ + "." + key;
  }
  YAML::Node node_;
  std::string name_, source_;
  std::map<std::string, bool> known_;
  std::optional<Error> error_;
};

}  // namespace

Result<RunConfig> parseRunConfig(const std::string& yaml_text, const std::string& source, RunConfig cfg) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    return Error{"malformed YAML: " + e.msg, source + ":" + std::to_string(e.mark.line + 1)};
  }
  if (root.IsNull()) return cfg;
  if (!root.IsMap()) return Error{"the config must be a mapping of sections", source};
  using SectionFill = std::function<void(Section&)>;
  auto& ex = cfg.explorer;
  auto& g = ex.graph;
  bool d_max_given = false;
  const std::map<std::string, SectionFill> sections = {
      {"sim",
       [&](Section& s) {
         s.field("max_sim_time_s", cfg.sim.max_sim_time_s)
             .field("physics_step_s", cfg.sim.physics_step_s)
             .field("progress_period_s", cfg.sim.progress_period_s);
       }},
      {"ground_truth",
       [&](Section& s) {
         s.field("resolution", cfg.ground_truth.resolution)
             .field("margin", cfg.ground_truth.margin)
             .field("point_radius", cfg.ground_truth.point_radius);
       }},
      {"sensor",
       [&](Section& s) {
         auto& c = cfg.sensor;
         s.field("azimuth_step_deg", c.azimuth_step_deg)
             .field("elevation_min_deg", c.elevation_min_deg)
             .field("elevation_max_deg", c.elevation_max_deg)
             .field("elevation_step_deg", c.elevation_step_deg)
             .field("d_max", c.d_max)
             .field("d_min", c.d_min)
             .field("rate_hz", c.rate_hz)
             .field("noise", c.noise)
             .field("range_noise_k", c.range_noise_k)
             .field("outlier_fraction", c.outlier_fraction)
             .field("dropout_fraction", c.dropout_fraction)
             .field("odometry_noise", c.odometry_noise)
             .field("odometry_sigma_m", c.odometry_sigma_m)
             .field("odometry_sigma_yaw_deg", c.odometry_sigma_yaw_deg);
       }},
      {"vehicle", [&](Section& s) { s.field("radius", cfg.vehicle.radius); }},
      {"explorer",
       [&](Section& s) {
         s.field("v_max", ex.v_max)
             .field("a_max", ex.a_max)
             .field("reach_radius", ex.reach_radius)
             .field("correction_range", ex.correction_range)
             .field("correction_confirmations", ex.correction_confirmations)
             .field("correction_visits", ex.correction_visits)
             .field("fly_through_nodes", ex.fly_through_nodes)
             .field("blocked_lookahead", ex.blocked_lookahead)
             .field("blocked_half_width", ex.blocked_half_width)
             .field("blocked_height", ex.blocked_height)
             .field("blocked_confirmations", ex.blocked_confirmations)
             .field("blocked_visit_margin", ex.blocked_visit_margin)
             .field("max_attempts", ex.max_attempts)
             .field("attempt_grace_s", ex.attempt_grace_s)
             .field("progress_timeout_s", ex.progress_timeout_s)
             .field("visit_wait_frames", ex.visit_wait_frames)
             .field("visit_clearance", ex.visit_clearance)
             .choice("local_motion", {{"optimised", [&] { ex.local_motion = planner::LocalMotion::Optimised; }},
                                      {"follower", [&] { ex.local_motion = planner::LocalMotion::Follower; }}})
             .choice("local_backend", {{"nlopt", [&] { ex.local.backend = trajopt::Backend::NLopt; }},
                                       {"ipopt", [&] { ex.local.backend = trajopt::Backend::Ipopt; }}});
       }},
      {"local_planner",
       [&](Section& s) {
         auto& lp = ex.local;
         s.field("grid_size_xy", lp.grid.size_xy)
             .field("grid_size_z", lp.grid.size_z)
             .field("grid_resolution", lp.grid.resolution)
             .field("grid_min_support", lp.grid.min_support)
             .field("grid_near_support_m2", lp.grid.near_support_m2)
             .field("horizon_m", lp.front_end.horizon_m)
             .field("limit_fraction", lp.limit_fraction)
             .field("cruise_fraction", lp.cruise_fraction)
             .field("knot_interval_s", lp.knot_interval_s)
             .field("clearance_safe_m", lp.clearance_safe_m)
             .field("clearance_hard_m", lp.clearance_hard_m)
             .field("field_margin_m", lp.field_margin_m)
             .field("attempts", lp.attempts)
             .field("follower_speed_fraction", lp.follower_speed_fraction)
             .field("keep_min_remaining_s", lp.keep_min_remaining_s);
       }},
      {"descriptor",
       [&](Section& s) {
         double d_max = g.descriptor.d_max;
         s.field("sector_deg", g.descriptor.sector_deg)
             .field("height", g.descriptor.height)
             .field("min_range", g.descriptor.min_range)
             .field("d_max", d_max)
             .field("min_support", g.descriptor.min_support)
             .field("support_abs", g.descriptor.support_abs)
             .field("support_rel", g.descriptor.support_rel);
         d_max_given = d_max != g.descriptor.d_max;
         g.descriptor.d_max = d_max;
       }},
      {"frontier",
       [&](Section& s) {
         auto& f = g.frontier;
         s.field("phi_d_deg", f.phi_d_deg)
             .field("tau_d", f.tau_d)
             .field("max_interval_deg", f.max_interval_deg)
             .field("clearance", f.clearance)
             .field("min_distance", f.min_distance)
             .field("step", f.step)
             .field("max_shift_deg", f.max_shift_deg)
             .field("merge_distance", f.merge_distance)
             .choice("heading_rule", {{"off", [&] { f.heading_rule = HeadingRule::Off; }},
                                      {"drop_containing", [&] { f.heading_rule = HeadingRule::DropContaining; }}})
             .choice("placement", {{"clearance", [&] { f.placement = Placement::Clearance; }},
                                   {"midpoint", [&] { f.placement = Placement::Midpoint; }}});
       }},
      {"visibility",
       [&](Section& s) {
         auto& v = g.visibility;
         s.field("window_deg", v.window_deg)
             .field("corridor_half_width", v.corridor_half_width)
             .field("target_check_half_width", v.target_check_half_width)
             .choice("rule", {{"corridor", [&] { v.rule = SightRule::Corridor; }},
                              {"window", [&] { v.rule = SightRule::Window; }}});
       }},
      {"graph",
       [&](Section& s) {
         s.field("min_node_spacing", g.min_node_spacing)
             .field("min_frontier_spacing", g.min_frontier_spacing)
             .field("redundancy_range", g.redundancy_range);
       }},
      {"global",
       [&](Section& s) {
         s.field("nearest_neighbour_first", ex.global.nearest_neighbour_first)
             .field("atsp_node_limit", ex.global.atsp_node_limit);
       }},
      {"dense",
       [&](Section& s) {
         auto& d = cfg.dense;
         s.field("resolution", d.grid.resolution)
             .field("p_hit", d.grid.p_hit)
             .field("p_miss", d.grid.p_miss)
             .field("p_min", d.grid.p_min)
             .field("p_max", d.grid.p_max)
             .field("p_occupied", d.grid.p_occupied)
             .field("p_free", d.grid.p_free)
             .field("cluster_min_cells", d.cluster.min_cells)
             .field("cluster_max_radius", d.cluster.max_radius_xy)
             .field("viewpoint_r_min", d.viewpoint.r_min)
             .field("viewpoint_r_max", d.viewpoint.r_max)
             .field("viewpoint_r_step", d.viewpoint.r_step)
             .field("viewpoint_angle_step_deg", d.viewpoint.angle_step_deg)
             .field("viewpoint_sample_cells", d.viewpoint.sample_cells)
             .field("viewpoint_min_visible_fraction", d.viewpoint.min_visible_fraction)
             .field("safety_margin", d.safety_margin)
             .field("covered_fraction", d.covered_fraction)
             .field("blocked_confirmations", d.blocked_confirmations)
             .field("blocked_lookahead_s", d.blocked_lookahead_s)
             .field("atsp_node_limit", d.atsp_node_limit)
             .field("stranded_plans", d.stranded_plans)
             .field("retreat_radius_m", d.retreat_radius_m)
             .field("wake_min_new_m3", d.wake_min_new_m3);
       }},
  };
  for (const auto& kv : root) {
    const std::string name = kv.first.as<std::string>();
    const auto it = sections.find(name);
    const std::string where = source + ":" + std::to_string(kv.first.Mark().line + 1);
    if (it == sections.end()) return Error{"unknown section '" + name + "'", where};
    if (!kv.second.IsMap()) return Error{"section '" + name + "' must be a mapping", where};
    Section s(kv.second, name, source);
    it->second(s);
    if (auto e = s.finish()) return *e;
  }
  // The descriptor sees what the sensor returns: its d_max follows the sensor unless given explicitly.
  if (!d_max_given) g.descriptor.d_max = cfg.sensor.d_max;
  // The local planner certifies clearance for the vehicle the simulator flies.
  ex.local.grid.vehicle_radius = cfg.vehicle.radius;
  if (Status s = cfg.validate(); !s) return Error{s.error().message, source + ": " + s.error().where};
  return cfg;
}

Result<RunConfig> loadRunConfig(const std::string& path, RunConfig base) {
  std::ifstream in(path);
  if (!in) return Error{"cannot open the config file", path};
  std::stringstream ss;
  ss << in.rdbuf();
  return parseRunConfig(ss.str(), path, std::move(base));
}

}  // namespace omnitopo::explore
