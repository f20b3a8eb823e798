#include "omnitopo/harness/ros/ros_edge.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <mavros_msgs/PositionTarget.h>
#include <nav_msgs/Path.h>
#include <quadrotor_msgs/PositionCommand.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include "omnitopo/harness/clock.h"

namespace omnitopo::harness::ros1 {

RosEdge::RosEdge(ros::NodeHandle& nh, ros::NodeHandle& pnh, const EdgeConfig& cfg, StatusFn status, SceneFn scene)
    : cfg_(cfg),
      status_fn_(std::move(status)),
      scene_fn_(std::move(scene)),
      supervisor_(cfg.watchdog),
      buffer_(cfg.pairing) {
  const auto hints = ros::TransportHints().tcpNoDelay();
  odom_sub_ = nh.subscribe(cfg.odom_topic, 200, &RosEdge::onOdometry, this, hints);
  cloud_sub_ = cfg.cloud_type == "PointCloud" ? nh.subscribe(cfg.cloud_topic, 10, &RosEdge::onCloud1, this, hints)
                                              : nh.subscribe(cfg.cloud_topic, 10, &RosEdge::onCloud2, this, hints);
  cmd_pub_ = pnh.advertise<quadrotor_msgs::PositionCommand>("position_cmd", 10);
  target_pub_ = pnh.advertise<mavros_msgs::PositionTarget>("setpoint_raw", 10);
  path_pub_ = pnh.advertise<nav_msgs::Path>("trajectory", 1, true);
  marker_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  status_pub_ = pnh.advertise<std_msgs::String>("status", 1, true);
  start_srv_ = pnh.advertiseService("start", &RosEdge::onStart, this);
  pause_srv_ = pnh.advertiseService("pause", &RosEdge::onPause, this);
  stop_srv_ = pnh.advertiseService("stop", &RosEdge::onStop, this);
  timer_ = nh.createTimer(ros::Duration(1.0 / cfg.setpoint_rate_hz), &RosEdge::onTimer, this);
}

double RosEdge::nowNode() const { return time_->toNode(ros::Time::now()); }

bool RosEdge::terminal() const {
  const Mode m = supervisor_.mode();
  return m == Mode::Holding || m == Mode::Stopped || m == Mode::Finished;
}

void RosEdge::reportAlarm() {
  if (auto alarm = supervisor_.takeAlarm()) ROS_ERROR("omnitopo: %s", alarm->c_str());
}

void RosEdge::publishSetpoint(double now) {
  const std::optional<Setpoint> sp = supervisor_.tick(now);
  reportAlarm();
  if (!sp) return;
  cmd_pub_.publish(positionCommandOf(*sp, *time_, cfg_.world_frame));
  target_pub_.publish(positionTargetOf(*sp, *time_));
  ++counters_.setpoints;
}

namespace {

// With use_sim_time, ros::Time::now() is 0 until the first /clock arrives: a message taken then would be
// timed about the clock's whole value ago, and the watchdog would fire at once.
bool clockStarted() { return !ros::Time::now().isZero(); }

}  // namespace

void RosEdge::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!clockStarted()) {
    ++counters_.before_clock;
    return;
  }
  if (!time_) time_ = TimeBase::at(msg->header.stamp);
  ++counters_.odometry;
  const double now = nowNode();
  const OdometrySample s = sampleOf(*msg, *time_);
  if (Status st = buffer_.add(s); !st) {
    ++counters_.odometry_rejected;
    const bool back = !buffer_.empty() && std::isfinite(s.stamp_s) && s.stamp_s <= buffer_.newest().stamp_s;
    supervisor_.fault(back ? Fault::TimeJumpedBack : Fault::BadOdometry, st.error().describe(), now);
    publishSetpoint(now);
    ready_cv_.notify_all();
    return;
  }
  supervisor_.odometry(now, s.T_W_B.translation());
  if (cfg_.autostart && supervisor_.mode() == Mode::Idle && supervisor_.start(now).ok())
    ROS_INFO("omnitopo: exploring (autostart)");
  tryPending();
}

void RosEdge::onCloud2(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  const double receipt = harness::steadySeconds();
  onCloud(msg->header, decodeCloud(viewOf(*msg)), receipt);
}

void RosEdge::onCloud1(const sensor_msgs::PointCloud::ConstPtr& msg) {
  const double receipt = harness::steadySeconds();
  onCloud(msg->header, decodeCloud1(*msg), receipt);
}

void RosEdge::onCloud(const std_msgs::Header& header, Result<DecodedCloud> decoded, double receipt_wall_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.clouds;
  if (last_cloud_seq_ && header.seq > *last_cloud_seq_ + 1) counters_.seq_gaps += header.seq - *last_cloud_seq_ - 1;
  last_cloud_seq_ = header.seq;
  if (!clockStarted()) {
    ++counters_.before_clock;
    return;
  }
  if (!time_) return;  // no odometry yet: nothing to pair with
  const double now = nowNode();
  if (header.frame_id != cfg_.cloud_frame) {
    supervisor_.fault(Fault::UnexpectedFrame,
                      "cloud in frame '" + header.frame_id + "', expected '" + cfg_.cloud_frame + "'", now);
    publishSetpoint(now);
    ready_cv_.notify_all();
    return;
  }
  if (!decoded.ok()) {
    ++counters_.decode_errors;
    ROS_WARN_THROTTLE(5.0, "omnitopo: cloud refused: %s", decoded.error().describe().c_str());
    return;
  }
  counters_.non_finite_points += decoded.value().non_finite;
  if (pending_) ++counters_.dropped;
  pending_ = Pending{time_->toNode(header.stamp), std::move(decoded.value().points), receipt_wall_s};
  tryPending();
}

void RosEdge::tryPending() {
  if (!pending_) return;
  const PoseAtStamp pose = buffer_.poseAt(pending_->stamp_node, cfg_.future_limit_s);
  if (pose.kind == PoseAtStamp::Kind::Later) return;
  if (pose.kind == PoseAtStamp::Kind::Refused) {
    ++counters_.refused;
    ROS_WARN_THROTTLE(5.0, "omnitopo: cloud refused: %s", pose.why.c_str());
    pending_.reset();
    return;
  }
  Frame f;
  f.stamp_s = pending_->stamp_node;
  f.T_W_B = pose.T_W_B;
  f.points_B.reserve(pending_->points_S.size());
  const Eigen::Isometry3f T_B_S = cfg_.T_B_S.cast<float>();
  for (const Point3f& p : pending_->points_S) f.points_B.push_back(T_B_S * p);
  ++counters_.paired;
  supervisor_.cloud(nowNode());
  if (ready_) ++counters_.dropped;  // the planner had not taken the previous one
  ready_ = std::move(f);
  ready_receipt_wall_s_ = pending_->receipt_wall_s;
  pending_.reset();
  ready_cv_.notify_all();
}

std::optional<Frame> RosEdge::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    ready_cv_.wait_for(lock, std::chrono::milliseconds(100),
                       [&] { return shutdown_ || terminal() || (ready_ && supervisor_.mode() == Mode::Exploring); });
    if (shutdown_ || terminal() || !ros::ok()) return std::nullopt;
    if (!ready_ || supervisor_.mode() != Mode::Exploring) {
      // Paused or idle: frames are not planned on, and not kept for later.
      if (ready_) ++counters_.dropped;
      ready_.reset();
      continue;
    }
    Frame f = std::move(*ready_);
    ready_.reset();
    f.stamp_s -= supervisor_.pausedTotal();
    if (f.stamp_s <= last_planned_stamp_) {  // stamped before a pause ended
      ++counters_.dropped;
      continue;
    }
    last_planned_stamp_ = f.stamp_s;
    planned_receipt_wall_s_ = ready_receipt_wall_s_;
    return f;
  }
}

SinkVerdict RosEdge::send(const Frame& frame, const planner::Step& step) {
  double planner_to_node = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    supervisor_.command(step.command.trajectory, step.command.replanned, step.command.finished);
    publishSetpoint(nowNode());
    counters_.latency_ms.push_back(1e3 * (harness::steadySeconds() - planned_receipt_wall_s_));
    counters_.plan_ms.push_back(step.timing.total_ms);
    ++counters_.planned;
    planner_to_node = supervisor_.pausedTotal();
    if (step.command.finished) ROS_INFO("omnitopo: exploration finished, holding");
  }
  if (step.command.replanned)
    path_pub_.publish(pathOf(step.command.trajectory, frame.stamp_s, planner_to_node, 0.1, *time_, cfg_.world_frame));
  if (marker_pub_.getNumSubscribers() > 0) {
    MarkerScene scene = baseScene(frame, step.command.trajectory, planner_to_node);
    if (scene_fn_) scene_fn_(frame, scene);
    marker_pub_.publish(markersOf(scene, *time_, cfg_.world_frame));
  }
  publishStatus();
  std::lock_guard<std::mutex> lock(mutex_);
  return terminal() ? SinkVerdict::Stop : SinkVerdict::Continue;
}

void RosEdge::plannerFailed(const std::string& why) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (time_) {
      const double now = nowNode();
      supervisor_.fault(Fault::PlannerFailed, why, now);
      publishSetpoint(now);
    }
  }
  publishStatus();
}

void RosEdge::shutdown() {
  std::lock_guard<std::mutex> lock(mutex_);
  shutdown_ = true;
  ready_cv_.notify_all();
}

void RosEdge::onTimer(const ros::TimerEvent&) {
  bool changed = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!time_) return;
    const Mode before = supervisor_.mode();
    publishSetpoint(nowNode());
    if (supervisor_.mode() != before) ready_cv_.notify_all();
    changed = supervisor_.mode() != status_mode_;
  }
  // A mode the status has not said yet (a watchdog fired, or a fault in a callback, once the loop has stopped
  // sending): said now, without the planner's figures, which are the loop thread's to read.
  if (changed) publishStatus(false);
}

bool RosEdge::onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const Status s = time_ ? supervisor_.start(nowNode()) : Status(Error{"no odometry received yet", "start"});
  res.success = s.ok();
  res.message = s.ok() ? "exploring" : s.error().describe();
  ready_cv_.notify_all();
  return true;
}

bool RosEdge::onPause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const Status s = time_ ? supervisor_.pause(nowNode()) : Status(Error{"not exploring", "pause"});
  if (s.ok()) publishSetpoint(nowNode());
  res.success = s.ok();
  res.message = s.ok() ? "paused" : s.error().describe();
  return true;
}

bool RosEdge::onStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (time_) {
    supervisor_.stop(nowNode());
    publishSetpoint(nowNode());
  }
  res.success = true;
  res.message = "stopped";
  ready_cv_.notify_all();
  return true;
}

namespace {
nlohmann::json percentiles(std::vector<double> v) {
  if (v.empty()) return {{"n", 0}};
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1)];
  };
  return {{"n", v.size()}, {"median", at(0.5)}, {"p99", at(0.99)}, {"max", v.back()}};
}
}  // namespace

nlohmann::json RosEdge::status(bool planner_figures) {
  nlohmann::json j;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status_mode_ = supervisor_.mode();
    j["mode"] = modeName(supervisor_.mode());
    if (auto f = supervisor_.lastFault()) j["fault"] = faultName(*f);
    const EdgeCounters& c = counters_;
    j["odometry"] = {{"received", c.odometry}, {"rejected", c.odometry_rejected}, {"before_clock", c.before_clock}};
    j["clouds"] = {{"received", c.clouds},
                   {"paired", c.paired},
                   {"refused", c.refused},
                   {"dropped", c.dropped},
                   {"seq_gaps", c.seq_gaps},
                   {"decode_errors", c.decode_errors},
                   {"non_finite_points", c.non_finite_points}};
    j["planned"] = c.planned;
    j["setpoints"] = c.setpoints;
    j["trajectory_id"] = supervisor_.trajectoryId();
    j["latency_ms"] = percentiles(c.latency_ms);
    j["plan_ms"] = percentiles(c.plan_ms);
  }
  if (status_fn_ && planner_figures) status_fn_(j);
  return j;
}

void RosEdge::publishStatus(bool planner_figures) {
  std_msgs::String msg;
  msg.data = status(planner_figures).dump();
  status_pub_.publish(msg);
}

}  // namespace omnitopo::harness::ros1
