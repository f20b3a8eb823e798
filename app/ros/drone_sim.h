#pragma once
// The simulator as a drone behind a driver: the world, ground truth and coverage of a run, an omnidirectional
// sensor, and a vehicle that follows position setpoints with a tracking lag (first order with velocity feed
// forward), checked against ground truth at every physics step. The fake drone driver node puts it behind ROS
// topics. ROS-free and C++17-clean (the driver's ROS code is C++17); coverage is scored here, never by the node.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"

namespace omnitopo::app_ros {

struct DroneSimConfig {
  std::string world = "maze_6x6";  ///< a built-in name or a world YAML path
  std::uint64_t seed = 1;          ///< sensor noise and built-in worlds, as `omnitopo explore --seed`
  std::string config_file;         ///< a run config YAML (sensor, vehicle, sim sections); empty: the defaults
  double tracking_lag_s = 0.1;     ///< time constant of the position error's decay, seconds (0: exact tracking)
};

class DroneSim {
 public:
  static Result<std::unique_ptr<DroneSim>> create(const DroneSimConfig& cfg);
  virtual ~DroneSim() = default;

  virtual double sensorPeriodS() const = 0;
  virtual double physicsStepS() const = 0;
  virtual double maxSimTimeS() const = 0;
  virtual Vec3 boundsMin() const = 0;
  virtual Vec3 boundsMax() const = 0;
  virtual double vehicleRadius() const = 0;
  virtual Vec3 position() const = 0;
  virtual Vec3 velocity() const = 0;
  /// The setpoint the vehicle tracks from now on.
  virtual void setSetpoint(const Vec3& p_W, const Vec3& v_W) = 0;
  /// One physics step; false once the vehicle has collided (it stays at the last free point).
  virtual bool step() = 0;
  /// A frame at the vehicle's true pose (points in the body frame); marks coverage.
  virtual std::vector<Point3f> capture(double stamp_s) = 0;
  virtual double coverage() const = 0;
  virtual std::size_t collisions() const = 0;
  virtual double pathLengthM() const = 0;
  virtual double minClearanceM() const = 0;
};

}  // namespace omnitopo::app_ros
