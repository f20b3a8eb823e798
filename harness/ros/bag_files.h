#pragma once
// Bags without ROS headers (callers may be C++20; ROS1's messages build as C++17 only): a recorded flight as a
// FrameSource (odometry + clouds, paired as the node pairs them, in the bag's order, so the same bag gives the same
// frames), and a CommandSink that writes a run as a bag rviz or Foxglove opens without the project.

#include <cstddef>
#include <memory>
#include <string>

#include "omnitopo/core/result.h"
#include "omnitopo/harness/edge_config.h"
#include "omnitopo/harness/exploration_loop.h"
#include "omnitopo/harness/marker_scene.h"

namespace omnitopo::harness {

/// Frames from a bag's odometry and cloud topics, with cfg's topics, cloud frame, extrinsic and pairing.
class BagFrames : public FrameSource {
 public:
  /// Error naming the file when it cannot be opened or lacks either topic.
  static Result<std::unique_ptr<BagFrames>> open(const std::string& path, const EdgeConfig& cfg);
  virtual std::size_t odometry() const = 0;  ///< odometry messages read
  virtual std::size_t clouds() const = 0;    ///< cloud messages read
  virtual std::size_t paired() const = 0;    ///< of which became frames
  virtual std::size_t refused() const = 0;   ///< no odometry near the stamp, another frame, undecodable
};

/// Writes each step: /odom, /tf (world → body), /cloud (frame body), and /omnitopo/position_cmd,
/// /omnitopo/setpoint_raw (at setpoint_rate_hz over the period after each frame), /omnitopo/trajectory (when
/// replanned) and /omnitopo/markers.
class BagWriter : public CommandSink {
 public:
  static Result<std::unique_ptr<BagWriter>> create(const std::string& path, double period_s, double setpoint_rate_hz,
                                                   SceneFn scene = {});
  /// Closes the bag (also on destruction).
  virtual void close() = 0;
  virtual std::size_t messages() const = 0;
};

}  // namespace omnitopo::harness
