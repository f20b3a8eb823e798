#pragma once
// The ROS1 edge: the harness's FrameSource and CommandSink over topics. Odometry and clouds come in on the
// spinner's thread, are paired (OdometryBuffer) and turned into body-frame frames with the configured extrinsic;
// the exploration loop takes them on the caller's thread. Setpoints go out at a fixed rate from a timer, sampled
// from the certified trajectory by the Supervisor, which also runs the watchdogs; a new trajectory also goes out at
// once (with its first setpoint, the trajectory and the markers). Services ~start, ~pause, ~stop.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <nlohmann/json.hpp>

#include "omnitopo/harness/edge_config.h"
#include "omnitopo/harness/exploration_loop.h"
#include "omnitopo/harness/marker_scene.h"
#include "omnitopo/harness/odometry_buffer.h"
#include "omnitopo/harness/ros/conversions.h"
#include "omnitopo/harness/ros/markers.h"
#include "omnitopo/harness/supervisor.h"

namespace omnitopo::harness::ros1 {

/// Counters and timings the status topic reports.
struct EdgeCounters {
  std::size_t odometry = 0, odometry_rejected = 0;
  std::size_t before_clock = 0;  ///< odometry and clouds that arrived before the first /clock (sim time): ignored
  std::size_t clouds = 0, paired = 0, refused = 0, dropped = 0, decode_errors = 0, seq_gaps = 0;
  std::size_t non_finite_points = 0;
  std::size_t setpoints = 0, planned = 0;
  std::vector<double> latency_ms;  ///< cloud receipt → its command's first setpoint published, one per frame planned
  std::vector<double> plan_ms;     ///< the policy's own total per iteration
};

class RosEdge final : public FrameSource, public CommandSink {
 public:
  /// Extra figures for the status topic (the planner's graph counts).
  using StatusFn = std::function<void(nlohmann::json&)>;

  /// Subscribes, advertises and starts the timer. Precondition: cfg.validate() is ok.
  RosEdge(ros::NodeHandle& nh, ros::NodeHandle& pnh, const EdgeConfig& cfg, StatusFn status = {}, SceneFn scene = {});

  std::optional<Frame> next() override;
  SinkVerdict send(const Frame& frame, const planner::Step& step) override;

  /// The planner failed (an Error or an exception): hold and say why.
  void plannerFailed(const std::string& why);
  /// Wakes next() to return nullopt (ROS shutdown).
  void shutdown();
  /// The status JSON now; with the planner's figures (StatusFn) only on the loop's thread, which owns the planner.
  nlohmann::json status(bool planner_figures = true);

 private:
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onCloud2(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void onCloud1(const sensor_msgs::PointCloud::ConstPtr& msg);
  void onCloud(const std_msgs::Header& header, Result<DecodedCloud> decoded, double receipt_wall_s);
  void tryPending();  // with mutex_ held
  void onTimer(const ros::TimerEvent&);
  bool onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onPause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  double nowNode() const;            // with mutex_ held, time base set
  void publishSetpoint(double now);  // with mutex_ held
  void reportAlarm();                // with mutex_ held
  void publishStatus(bool planner_figures = true);
  bool terminal() const;  // with mutex_ held

  EdgeConfig cfg_;
  StatusFn status_fn_;
  SceneFn scene_fn_;
  ros::Subscriber odom_sub_, cloud_sub_;
  ros::Publisher cmd_pub_, target_pub_, path_pub_, marker_pub_, status_pub_;
  ros::ServiceServer start_srv_, pause_srv_, stop_srv_;
  ros::Timer timer_;

  mutable std::mutex mutex_;
  std::condition_variable ready_cv_;
  Supervisor supervisor_;
  OdometryBuffer buffer_;
  std::optional<TimeBase> time_;
  struct Pending {
    double stamp_node = 0.0;
    std::vector<Point3f> points_S;
    double receipt_wall_s = 0.0;
  };
  std::optional<Pending> pending_;  // a cloud newer than the newest odometry
  std::optional<Frame> ready_;      // paired, body frame, node time
  double ready_receipt_wall_s_ = 0.0, planned_receipt_wall_s_ = 0.0;
  double last_planned_stamp_ = -1e300;
  std::optional<std::uint32_t> last_cloud_seq_;
  bool shutdown_ = false;
  Mode status_mode_ = Mode::Idle;  // the mode the latest status said
  EdgeCounters counters_;
};

}  // namespace omnitopo::harness::ros1
