#pragma once
// The real-time side of the edge, without ROS: what setpoint goes to the vehicle at each tick of the setpoint
// timer. Exploring, it samples the certified trajectory; paused, stopped, finished or after a fault it holds a
// hover setpoint. The watchdogs (stale odometry, stale clouds, bad odometry, a cloud in an unexpected frame, time
// jumping back, the planner failing) latch a hold at the vehicle's latest measured position and say why once.

#include <cstdint>
#include <optional>
#include <string>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/planner/trajectory.h"

namespace omnitopo::harness {

/// One setpoint: position, velocity, acceleration (world frame), heading fixed at 0 as the planner flies.
struct Setpoint {
  double t_s = 0.0;  ///< node time it was sampled at, seconds
  Vec3 p_W = Vec3::Zero();
  Vec3 v_W = Vec3::Zero();
  Vec3 a_W = Vec3::Zero();
  double yaw = 0.0;                 ///< rad
  bool hover = false;               ///< a hold: v = a = 0
  std::uint32_t trajectory_id = 0;  ///< the trajectory sampled (0: none, a hold)
};

/// How old the inputs may get before the vehicle is stopped.
struct WatchdogConfig {
  double odometry_timeout_s = 0.1;  ///< no odometry for longer than this while exploring: hold
  double cloud_timeout_s = 1.0;     ///< no usable cloud for longer than this while exploring: hold
  /// Names the bad field.
  Status validate() const;
};

/// What the node is doing.
enum class Mode {
  Idle,       ///< not started: holds where odometry says the vehicle is
  Exploring,  ///< planning on each frame and flying its trajectory
  Paused,     ///< holds where the trajectory stood; start resumes (the planner's clock skips the pause)
  Holding,    ///< a watchdog fired: holds until stopped
  Finished,   ///< exploration complete: holds at the trajectory's end
  Stopped,    ///< stopped by the operator: holds
};
/// "idle", "exploring", ...
const char* modeName(Mode m);

/// Why a hold was latched.
enum class Fault { StaleOdometry, StaleCloud, BadOdometry, UnexpectedFrame, TimeJumpedBack, PlannerFailed };
/// "stale odometry", ...
const char* faultName(Fault f);

/// The mode machine and the setpoint it implies. Times are node seconds (one clock for every call).
class Supervisor {
 public:
  /// Precondition: cfg.validate() is ok.
  explicit Supervisor(const WatchdogConfig& cfg);

  /// A good odometry sample arrived at node time `now` with the vehicle at p_W.
  void odometry(double now, const Vec3& p_W);
  /// A usable cloud (paired with odometry) arrived at node time `now`.
  void cloud(double now);
  /// The planner's command: a new trajectory (in planner time) when replanned; finished ends exploration.
  void command(const planner::Trajectory& trajectory, bool replanned, bool finished);
  /// Latches a hold (from any mode but Holding, Stopped and Finished): why carries the figure.
  void fault(Fault f, const std::string& why, double now);

  /// Idle or Paused → Exploring. Error saying why otherwise (a fault is not resumed: restart the node).
  Status start(double now);
  /// Exploring → Paused.
  Status pause(double now);
  /// Any mode → Stopped.
  void stop(double now);

  /// The setpoint for node time `now`, after the timed watchdogs (stale inputs, time back) have run; nullopt
  /// before the first odometry. A hold never moves: its position is fixed when it begins (HARN-3).
  std::optional<Setpoint> tick(double now);
  /// The alarm of the latest fault, once: nullopt after it was taken or when there was none.
  std::optional<std::string> takeAlarm();

  Mode mode() const noexcept { return mode_; }
  std::optional<Fault> lastFault() const noexcept { return fault_; }
  /// Planner time for node time now: node time less every pause so far.
  double plannerTime(double now) const noexcept { return now - paused_total_; }
  /// Planner time for node time now.
  double pausedTotal() const noexcept { return paused_total_; }
  std::uint32_t trajectoryId() const noexcept { return trajectory_id_; }

 private:
  void hold(Mode m, double now);
  Vec3 currentSetpointPosition(double now) const;

  WatchdogConfig cfg_;
  Mode mode_ = Mode::Idle;
  std::optional<Fault> fault_;
  std::optional<std::string> alarm_;
  std::optional<Vec3> odom_p_W_;
  double last_odom_ = 0.0, last_cloud_ = 0.0, last_tick_ = -1e300;
  std::optional<planner::Trajectory> trajectory_;  // planner time
  std::uint32_t trajectory_id_ = 0;
  Vec3 hold_p_W_ = Vec3::Zero();
  double paused_since_ = 0.0, paused_total_ = 0.0;
};

}  // namespace omnitopo::harness
