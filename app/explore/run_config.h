#pragma once
// Everything one simulated exploration run is configured by, with defaults, and its YAML form: nested as the
// structs nest, every key optional and declared once with its unit and doc (run_config_keys.cpp), unknown keys an
// error with their line.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "omnitopo/app/explore/depth_source.h"
#include "omnitopo/baselines/dense/dense_explorer.h"
#include "omnitopo/core/result.h"
#include "omnitopo/planner/explorer.h"
#include "omnitopo/planner/vehicle_limits.h"
#include "omnitopo/sim/ground_truth.h"
#include "omnitopo/sim/sensor.h"

namespace omnitopo::explore {

/// The simulation loop's own settings.
struct SimConfig {
  double max_sim_time_s = 3600.0;  ///< the run stops here, finished or not
  double physics_step_s = 0.01;    ///< the vehicle is moved and checked at this period, seconds
  double progress_period_s = 1.0;  ///< progress.csv gets a row at this period, seconds
  Status validate() const;
};

/// One run's configuration.
struct RunConfig {
  SimConfig sim;
  sim::GroundTruthConfig ground_truth;
  sim::SensorConfig sensor;
  /// The one value of the vehicle's limits: the simulator's collision sphere, the explorer, its motions and
  /// their certificate, and the dense baseline all use it.
  planner::VehicleLimits vehicle;
  planner::ExplorerConfig explorer;
  dense::DenseConfig dense;  ///< the dense baseline (`--method dense`)
  DepthConfig depth;         ///< ray-cast (default) or stereo depth (`--depth stereo`)
  /// Sets every seed (sensor noise, rendered textures and noise, built-in world, ATSP) from one number.
  void setSeed(std::uint64_t seed);
  /// Checks every part and their agreement (the descriptor's d_max is the sensor's); an Error's `where` is the
  /// full key (explorer.local.front_end.window_edge_m) when the part names one.
  Status validate() const;
};

/// The defaults, with the paper's limits (v_max 2 m/s, a_max 2 m/s²); point-cloud map points mark the cells
/// within 0.1 m (ground_truth.point_radius), so that a sparse scanned surface is closed.
RunConfig defaultRunConfig();

/// Reads a YAML config over base (sections sim, ground_truth, sensor, vehicle, explorer, dense, depth, nested as the
/// structs nest). An Error names file:line and the full key, for a key it cannot read and for one that fails
/// validation (file alone when the key was not in the file).
Result<RunConfig> loadRunConfig(const std::string& path, RunConfig base = defaultRunConfig());
/// The same from text (source names it in errors).
Result<RunConfig> parseRunConfig(const std::string& yaml_text, const std::string& source,
                                 RunConfig base = defaultRunConfig());

/// cfg as YAML: every key with its value, unit and doc (as a comment), nested as the structs nest; it reads back
/// to cfg.
std::string printRunConfig(const RunConfig& cfg);
/// cfg as JSON, nested likewise (every key's value; enums by name).
nlohmann::json runConfigJson(const RunConfig& cfg);

}  // namespace omnitopo::explore
