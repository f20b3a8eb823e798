// fake_drone: the simulator behind ROS topics, a stand-in for a real drone's driver. It owns the clock (/clock,
// for nodes run with /use_sim_time), publishes odometry at the physics rate and clouds at the sensor rate, and
// follows the setpoints it receives (quadrotor_msgs/PositionCommand) with a tracking lag. It ends when the node's
// status says it finished or holds, when the vehicle collides or the time runs out, and writes what the
// simulator measured (coverage, collisions, path) with the node's last status to ~result as JSON.
#include <cstdio>
#include <fstream>
#include <mutex>
#include <thread>

#include <quadrotor_msgs/PositionCommand.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <nlohmann/json.hpp>

#include "app/ros/drone_sim.h"
#include "harness/ros/conversions.h"
#include "harness/ros/ros_edge.h"

namespace {

struct Inbox {
  std::mutex m;
  bool have_setpoint = false;
  omnitopo::Vec3 p = omnitopo::Vec3::Zero(), v = omnitopo::Vec3::Zero();
  std::size_t setpoints = 0;
  nlohmann::json status;
};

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
  auto created = omnitopo::app_ros::DroneSim::create(cfg);
  if (!created.ok()) {
    ROS_FATAL("fake_drone: %s", created.error().describe().c_str());
    return 1;
  }
  omnitopo::app_ros::DroneSim& sim = *created.value();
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
  clock_pub.publish(clk);
  // Wait (wall time) for the node: its subscriptions to odometry and clouds, and its setpoints' publisher.
  const ros::WallTime wait_until = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::ok() &&
         (odom_pub.getNumSubscribers() == 0 || cloud_pub.getNumSubscribers() == 0 || cmd_sub.getNumPublishers() == 0)) {
    if (ros::WallTime::now() > wait_until) {
      ROS_FATAL("fake_drone: no node subscribed to odom and cloud within 60 s");
      return 1;
    }
    clock_pub.publish(clk);
    ros::WallDuration(0.05).sleep();
  }

  const double dt = sim.physicsStepS();
  const int substeps = std::max(1, static_cast<int>(std::lround(sim.sensorPeriodS() / dt)));
  std::size_t odometry = 0, clouds = 0;
  std::string end = "time out";
  const ros::WallTime wall_start = ros::WallTime::now();
  double t = 0.0;
  for (long k = 0; ros::ok(); ++k) {
    t = static_cast<double>(k) * dt;
    if (t > max_sim_time) break;
    clk.clock = time.toRos(t);
    clock_pub.publish(clk);
    omnitopo::harness::OdometrySample s;
    s.stamp_s = t;
    s.T_W_B.translation() = sim.position();
    s.v_W = sim.velocity();
    odom_pub.publish(omnitopo::harness::ros1::odometryOf(s, time, "world", "body"));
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
      ROS_INFO("fake_drone: sim %.0f s, wall %.0f s, coverage %.1f %%", t, (ros::WallTime::now() - wall_start).toSec(),
               100.0 * sim.coverage());
    if (k % substeps == 0) {
      cloud_pub.publish(omnitopo::harness::ros1::cloudOf(sim.capture(t), clk.clock, "body"));
      ++clouds;
    }
    // Pace: sim time runs rate_factor times faster than the wall clock.
    const ros::WallTime due = wall_start + ros::WallDuration((t + dt) / rate_factor);
    if (due > ros::WallTime::now()) (due - ros::WallTime::now()).sleep();
    {
      std::lock_guard<std::mutex> lock(inbox.m);
      if (inbox.have_setpoint) sim.setSetpoint(inbox.p, inbox.v);
      const std::string mode = inbox.status.is_object() ? inbox.status.value("mode", "") : "";
      if (mode == "finished" || mode == "holding" || mode == "stopped") {
        end = mode;
        break;
      }
    }
    if (!sim.step()) {
      end = "collision";
      break;
    }
  }
  const double wall = (ros::WallTime::now() - wall_start).toSec();
  nlohmann::json r;
  {
    std::lock_guard<std::mutex> lock(inbox.m);
    r["node_status"] = inbox.status;
    r["setpoints_received"] = inbox.setpoints;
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
