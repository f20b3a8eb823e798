// fake_drone: the simulator behind ROS topics, a stand-in for a real drone's driver. It owns the clock (/clock,
// for nodes run with /use_sim_time), publishes odometry at the physics rate and clouds at the sensor rate, and
// follows the setpoints it receives (quadrotor_msgs/PositionCommand) with a tracking lag. It ends when the node's
// status says it finished or holds, when the vehicle collides or the time runs out, and writes what the
// simulator measured (coverage, collisions, path) with the node's last status to ~result as JSON.
// ~fault injects one watchdog case at sim time ~fault_at_s (stale_odometry, stale_clouds: stop publishing them;
// nan_pose, time_back: one odometry message with a NaN position or stamped 1 s back; wrong_frame: one cloud in
// another frame), and the result says what the setpoints did after it. ~odometry_before_clock publishes that
// many odometry messages (stamped just before the sim clock's origin) once the node has subscribed and before
// the clock runs, as a driver or a bag may: the node must not take them as measured long ago.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include <quadrotor_msgs/PositionCommand.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <nlohmann/json.hpp>

#include "omnitopo/app/ros/drone_sim.h"
#include "omnitopo/harness/ros/conversions.h"
#include "omnitopo/harness/ros/ros_edge.h"

namespace {

struct Inbox {
  std::mutex m;
  bool have_setpoint = false;
  omnitopo::Vec3 p = omnitopo::Vec3::Zero(), v = omnitopo::Vec3::Zero();
  std::size_t setpoints = 0;
  std::vector<double> stamps_s;  // sim time of each setpoint received, in arrival order
  nlohmann::json status;
  // After a fault was injected: every setpoint received, in arrival order.
  bool recording = false;
  struct Received {
    double stamp_s;
    omnitopo::Vec3 p, v, a, vehicle;  // vehicle: where the simulated vehicle was when it arrived
  };
  std::vector<Received> after_fault;
  bool last_hover = true;            // the latest setpoint was a hover (zero velocity and acceleration)
  bool flying_at_injection = false;  // the latest setpoint before the fault was not a hover
  omnitopo::Vec3 vehicle = omnitopo::Vec3::Zero();
};

enum class FaultKind { None, StaleOdometry, StaleClouds, NanPose, TimeBack, WrongFrame };

bool faultOf(const std::string& name, FaultKind& out) {
  const std::pair<const char*, FaultKind> kinds[] = {{"", FaultKind::None},
                                                     {"stale_odometry", FaultKind::StaleOdometry},
                                                     {"stale_clouds", FaultKind::StaleClouds},
                                                     {"nan_pose", FaultKind::NanPose},
                                                     {"time_back", FaultKind::TimeBack},
                                                     {"wrong_frame", FaultKind::WrongFrame}};
  for (const auto& [n, k] : kinds)
    if (name == n) {
      out = k;
      return true;
    }
  return false;
}

// What the setpoints did after the fault: hovers (zero velocity and acceleration) from some setpoint on, all at
// one point, and whether that point is a position the drone published as odometry (the measured position).
nlohmann::json faultFigures(const std::vector<Inbox::Received>& after, const std::deque<omnitopo::Vec3>& published,
                            double injected_at, double origin_s) {
  nlohmann::json j;
  std::size_t first_hover = after.size();
  for (std::size_t i = after.size(); i-- > 0;) {
    if (!(after[i].v.isZero() && after[i].a.isZero() && after[i].p == after.back().p)) break;
    first_hover = i;
  }
  j["injected_at_s"] = injected_at;
  j["setpoints_after"] = after.size();
  j["flying_setpoints_after"] = first_hover;
  j["hover_setpoints"] = after.size() - first_hover;
  if (first_hover == after.size()) return j;
  const Inbox::Received& h = after[first_hover];
  j["hold"] = {h.p.x(), h.p.y(), h.p.z()};
  j["first_hover_stamp_s"] = h.stamp_s - origin_s;
  j["vehicle_to_hold_m"] = (h.vehicle - h.p).norm();
  bool measured = false;
  for (const omnitopo::Vec3& q : published) measured |= q == h.p;
  j["hold_is_a_measured_position"] = measured;
  return j;
}

template <class T>
T param(ros::NodeHandle& pnh, const std::string& name, T fallback) {
  T v = fallback;
  pnh.param(name, v, fallback);
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "fake_drone");
  ros::NodeHandle nh, pnh("~");
  omnitopo::app_ros::DroneSimConfig cfg;
  cfg.world = param<std::string>(pnh, "world", cfg.world);
  cfg.seed = static_cast<std::uint64_t>(param<int>(pnh, "seed", 1));
  cfg.config_file = param<std::string>(pnh, "config", "");
  cfg.tracking_lag_s = param<double>(pnh, "tracking_lag_s", cfg.tracking_lag_s);
  const double rate_factor = param<double>(pnh, "rate_factor", 1.0);
  const std::string result_path = param<std::string>(pnh, "result", "");
  const std::string status_topic = param<std::string>(pnh, "node_status", "/omnitopo_node/status");
  const std::string command_topic = param<std::string>(pnh, "setpoint_topic", "/omnitopo_node/position_cmd");
  FaultKind fault = FaultKind::None;
  const std::string fault_name = param<std::string>(pnh, "fault", "");
  if (!faultOf(fault_name, fault)) {
    ROS_FATAL("fake_drone: ~fault must be stale_odometry, stale_clouds, nan_pose, time_back or wrong_frame, not '%s'",
              fault_name.c_str());
    return 1;
  }
  const double fault_at = param<double>(pnh, "fault_at_s", 20.0);
  // Once the node holds or finishes, the drone runs this much longer (sim time) to see the setpoints stay put.
  const double linger = param<double>(pnh, "linger_s", 1.0);
  const int odometry_before_clock = param<int>(pnh, "odometry_before_clock", 0);
  auto created = omnitopo::app_ros::DroneSim::create(cfg);
  if (!created.ok()) {
    ROS_FATAL("fake_drone: %s", created.error().describe().c_str());
    return 1;
  }
  omnitopo::app_ros::DroneSim& sim = *created.value();
  // The world's bounds, for whoever starts the node: it flies them, as the in-process run does.
  const omnitopo::Vec3 lo = sim.boundsMin(), hi = sim.boundsMax();
  pnh.setParam("world_bounds_min", std::vector<double>{lo.x(), lo.y(), lo.z()});
  pnh.setParam("world_bounds_max", std::vector<double>{hi.x(), hi.y(), hi.z()});
  const double max_sim_time = param<double>(pnh, "max_sim_time_s", sim.maxSimTimeS());
  if (!(rate_factor > 0.0)) {
    ROS_FATAL("fake_drone: ~rate_factor must be positive");
    return 1;
  }

  Inbox inbox;
  auto clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  auto odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 100);
  auto cloud_pub = nh.advertise<sensor_msgs::PointCloud2>("cloud", 10);
  auto tf_pub = nh.advertise<tf2_msgs::TFMessage>("/tf", 100);
  const auto hints = ros::TransportHints().tcpNoDelay();
  auto cmd_sub = nh.subscribe<quadrotor_msgs::PositionCommand>(
      command_topic, 100,
      [&](const quadrotor_msgs::PositionCommand::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(inbox.m);
        inbox.p = omnitopo::Vec3(m->position.x, m->position.y, m->position.z);
        inbox.v = omnitopo::Vec3(m->velocity.x, m->velocity.y, m->velocity.z);
        inbox.have_setpoint = true;
        ++inbox.setpoints;
        inbox.stamps_s.push_back(m->header.stamp.toSec());
        const auto isZero = [](const geometry_msgs::Vector3& x) { return x.x == 0.0 && x.y == 0.0 && x.z == 0.0; };
        inbox.last_hover = isZero(m->velocity) && isZero(m->acceleration);
        if (inbox.recording) {
          const auto vec = [](const geometry_msgs::Vector3& x) { return omnitopo::Vec3(x.x, x.y, x.z); };
          inbox.after_fault.push_back(
              {m->header.stamp.toSec(), inbox.p, vec(m->velocity), vec(m->acceleration), inbox.vehicle});
        }
      },
      ros::VoidConstPtr(), hints);
  auto status_sub = nh.subscribe<std_msgs::String>(status_topic, 10, [&](const std_msgs::String::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(inbox.m);
    inbox.status = nlohmann::json::parse(m->data, nullptr, false);
  });
  ros::AsyncSpinner spinner(1);
  spinner.start();

  // The sim clock starts at a whole second > 0 (ROS treats time 0 as "no clock yet").
  const ros::Time origin(100, 0);
  const omnitopo::harness::ros1::TimeBase time{origin};
  rosgraph_msgs::Clock clk;
  clk.clock = origin;
  if (odometry_before_clock == 0) clock_pub.publish(clk);
  // Wait (wall time) for the node: its subscriptions to odometry and clouds, and its setpoints' publisher.
  const ros::WallTime wait_until = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::ok() &&
         (odom_pub.getNumSubscribers() == 0 || cloud_pub.getNumSubscribers() == 0 || cmd_sub.getNumPublishers() == 0)) {
    if (ros::WallTime::now() > wait_until) {
      ROS_FATAL("fake_drone: no node subscribed to odom and cloud within 60 s");
      return 1;
    }
    if (odometry_before_clock == 0) clock_pub.publish(clk);
    ros::WallDuration(0.05).sleep();
  }
  for (int i = 0; i < odometry_before_clock; ++i) {
    omnitopo::harness::OdometrySample early;
    early.stamp_s = -0.5 + 0.001 * static_cast<double>(i);
    early.T_W_B.translation() = sim.position();
    odom_pub.publish(omnitopo::harness::ros1::odometryOf(early, time, "world", "body"));
    ros::WallDuration(0.01).sleep();
  }

  const double dt = sim.physicsStepS();
  const int substeps = std::max(1, static_cast<int>(std::lround(sim.sensorPeriodS() / dt)));
  std::size_t odometry = 0, clouds = 0;
  std::string end = "time out";
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wallSeconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  double t = 0.0;
  double end_at = std::numeric_limits<double>::infinity();
  bool injected = false, odometry_on = true, clouds_on = true;
  std::deque<omnitopo::Vec3> published;  // the positions of the last 10 s of odometry
  for (long k = 0; ros::ok(); ++k) {
    t = static_cast<double>(k) * dt;
    if (t > max_sim_time || t >= end_at) break;
    clk.clock = time.toRos(t);
    clock_pub.publish(clk);
    omnitopo::harness::OdometrySample s;
    s.stamp_s = t;
    s.T_W_B.translation() = sim.position();
    s.v_W = sim.velocity();
    bool bad_frame = false;
    if (fault != FaultKind::None && !injected && t >= fault_at) {
      injected = true;
      std::lock_guard<std::mutex> lock(inbox.m);
      inbox.recording = true;
      inbox.flying_at_injection = !inbox.last_hover;
      switch (fault) {
        case FaultKind::StaleOdometry: odometry_on = false; break;
        case FaultKind::StaleClouds: clouds_on = false; break;
        case FaultKind::NanPose: {
          omnitopo::harness::OdometrySample bad = s;
          bad.T_W_B.translation().x() = std::numeric_limits<double>::quiet_NaN();
          odom_pub.publish(omnitopo::harness::ros1::odometryOf(bad, time, "world", "body"));
          break;
        }
        case FaultKind::TimeBack: {
          omnitopo::harness::OdometrySample back = s;
          back.stamp_s = t - 1.0;
          odom_pub.publish(omnitopo::harness::ros1::odometryOf(back, time, "world", "body"));
          break;
        }
        case FaultKind::WrongFrame: bad_frame = true; break;
        case FaultKind::None: break;
      }
      ROS_INFO("fake_drone: injected %s at sim %.2f s", fault_name.c_str(), t);
    }
    if (odometry_on) {
      odom_pub.publish(omnitopo::harness::ros1::odometryOf(s, time, "world", "body"));
      published.push_back(s.T_W_B.translation());
      if (published.size() > static_cast<std::size_t>(10.0 / dt)) published.pop_front();
    }
    tf2_msgs::TFMessage tf;
    geometry_msgs::TransformStamped tr;
    tr.header.stamp = clk.clock;
    tr.header.frame_id = "world";
    tr.child_frame_id = "body";
    tr.transform.translation.x = s.T_W_B.translation().x();
    tr.transform.translation.y = s.T_W_B.translation().y();
    tr.transform.translation.z = s.T_W_B.translation().z();
    tr.transform.rotation.w = 1.0;
    tf.transforms.push_back(tr);
    tf_pub.publish(tf);
    ++odometry;
    if (k % (200 * substeps) == 0)
      ROS_INFO("fake_drone: sim %.0f s, wall %.0f s, coverage %.1f %%", t, wallSeconds(), 100.0 * sim.coverage());
    if (k % substeps == 0 && clouds_on) {
      cloud_pub.publish(omnitopo::harness::ros1::cloudOf(sim.capture(t), clk.clock, bad_frame ? "camera" : "body"));
      ++clouds;
    } else if (bad_frame) {
      cloud_pub.publish(omnitopo::harness::ros1::cloudOf(sim.capture(t), clk.clock, "camera"));
    }
    // Pace: sim time runs rate_factor times faster than the wall clock. On the steady clock, whose sleep_until
    // returns at once for a time already past: a ros::WallDuration that turned negative between a check and its
    // sleep() slept for ~2^32 s (its seconds go to nanosleep as unsigned) and through SIGINT, a hang CI met.
    std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                   std::chrono::duration<double>((t + dt) / rate_factor)));
    {
      std::lock_guard<std::mutex> lock(inbox.m);
      if (inbox.have_setpoint) sim.setSetpoint(inbox.p, inbox.v);
      const std::string mode = inbox.status.is_object() ? inbox.status.value("mode", "") : "";
      if ((mode == "finished" || mode == "holding" || mode == "stopped") && !std::isfinite(end_at)) {
        end = mode;
        end_at = t + linger;
      }
    }
    if (!sim.step()) {
      end = "collision";
      break;
    }
    std::lock_guard<std::mutex> lock(inbox.m);
    inbox.vehicle = sim.position();
  }
  const double wall = wallSeconds();
  nlohmann::json r;
  {
    std::lock_guard<std::mutex> lock(inbox.m);
    r["node_status"] = inbox.status;
    r["setpoints_received"] = inbox.setpoints;
    // The setpoints' rate on the node's clock (sim time), from their stamps.
    std::vector<double> gaps;
    for (std::size_t i = 1; i < inbox.stamps_s.size(); ++i) gaps.push_back(inbox.stamps_s[i] - inbox.stamps_s[i - 1]);
    if (!gaps.empty()) {
      std::sort(gaps.begin(), gaps.end());
      r["setpoint_gap_ms"] = {{"median", 1e3 * gaps[gaps.size() / 2]},
                              {"p99", 1e3 * gaps[std::min(gaps.size() - 1, gaps.size() * 99 / 100)]},
                              {"max", 1e3 * gaps.back()}};
      r["setpoint_rate_hz"] = static_cast<double>(gaps.size()) / (inbox.stamps_s.back() - inbox.stamps_s.front());
    }
    if (fault != FaultKind::None) {
      r["fault"] = faultFigures(inbox.after_fault, published, fault_at, origin.toSec());
      r["fault"]["kind"] = fault_name;
      r["fault"]["flying_at_injection"] = inbox.flying_at_injection;
    }
  }
  r["end"] = end;
  r["finished"] = end == "finished";
  r["coverage"] = sim.coverage();
  r["collisions"] = sim.collisions();
  r["sim_time_s"] = t;
  r["path_length_m"] = sim.pathLengthM();
  r["min_clearance_m"] = sim.minClearanceM();
  r["odometry_published"] = odometry;
  r["clouds_published"] = clouds;
  r["wall_s"] = wall;
  r["tracking_lag_s"] = cfg.tracking_lag_s;
  r["rate_factor"] = rate_factor;
  std::printf("%s\n", r.dump().c_str());
  if (!result_path.empty()) std::ofstream(result_path) << r.dump(2) << "\n";
  ros::shutdown();
  return 0;
}
