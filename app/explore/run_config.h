#pragma once
// Everything one simulated exploration run is configured by, with defaults, and its YAML form (every key
// optional, unknown keys an error with their line).

#include <cstdint>
#include <string>

#include "baselines/dense/dense_explorer.h"
#include "core/result.h"
#include "planner/explorer.h"
#include "sim/ground_truth.h"
#include "sim/sensor.h"
#include "sim/vehicle.h"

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
  sim::VehicleConfig vehicle;
  planner::ExplorerConfig explorer;
  dense::DenseConfig dense;  ///< the dense baseline (`--method dense`); v_max, a_max from explorer
  /// Sets every seed (sensor noise, built-in world, ATSP) from one number.
  void setSeed(std::uint64_t seed);
  /// Checks every part and their agreement (the descriptor's d_max is the sensor's).
  Status validate() const;
};

/// The defaults, with the paper's limits (v_max 2 m/s, a_max 2 m/s²); point-cloud map points mark the cells
/// within 0.1 m (ground_truth.point_radius), so that a sparse scanned surface is closed.
RunConfig defaultRunConfig();

/// Reads a YAML config over the defaults: sections sim, ground_truth, sensor, vehicle, explorer, descriptor,
/// frontier, visibility, graph, global, dense. An Error names file:line and the key.
Result<RunConfig> loadRunConfig(const std::string& path, RunConfig base = defaultRunConfig());
/// The same from text (source names it in errors).
Result<RunConfig> parseRunConfig(const std::string& yaml_text, const std::string& source,
                                 RunConfig base = defaultRunConfig());

}  // namespace omnitopo::explore
