#include <deque>
#include <optional>

#include <mavros_msgs/PositionTarget.h>
#include <quadrotor_msgs/PositionCommand.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include "omnitopo/harness/ros/bag_files.h"
#include "omnitopo/harness/ros/conversions.h"
#include "omnitopo/harness/ros/markers.h"

namespace omnitopo::harness {

namespace {

using ros1::TimeBase;

class RosBagFrames final : public BagFrames {
 public:
  explicit RosBagFrames(const EdgeConfig& cfg) : cfg_(cfg), buffer_(cfg.pairing) {}
  Status open(const std::string& path);
  std::optional<Frame> next() override;
  std::size_t odometry() const override { return odometry_; }
  std::size_t clouds() const override { return clouds_; }
  std::size_t paired() const override { return paired_; }
  std::size_t refused() const override { return refused_; }

 private:
  std::optional<Frame> pair();  // the oldest waiting cloud, when the odometry read so far allows
  EdgeConfig cfg_;
  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;
  rosbag::View::iterator it_;
  OdometryBuffer buffer_;
  std::optional<TimeBase> time_;
  struct Cloud {
    double stamp = 0.0;
    std::vector<Point3f> points_S;
  };
  std::deque<Cloud> pending_;
  double last_stamp_ = -1e300;
  std::size_t clouds_ = 0, paired_ = 0, refused_ = 0, odometry_ = 0;
};

class RosBagWriter final : public BagWriter {
 public:
  Status create(const std::string& path, double period_s, double setpoint_rate_hz, SceneFn scene);
  SinkVerdict send(const Frame& frame, const planner::Step& step) override;
  void close() override { bag_.close(); }
  std::size_t messages() const override { return messages_; }

 private:
  rosbag::Bag bag_;
  double period_s_ = 0.1, rate_hz_ = 50.0;
  SceneFn scene_;
  TimeBase time_{ros::Time(1000000000, 0)};  // node time 0: a fixed, plausible date, so the bag is reproducible
  std::size_t messages_ = 0;
  std::uint32_t trajectory_id_ = 0;
};

Status RosBagFrames::open(const std::string& path) {
  try {
    bag_.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    return Error{std::string("cannot open the bag: ") + e.what(), path};
  }
  view_ = std::make_unique<rosbag::View>(bag_, rosbag::TopicQuery({cfg_.odom_topic, cfg_.cloud_topic}));
  bool has_odom = false, has_cloud = false;
  for (const rosbag::ConnectionInfo* c : view_->getConnections()) {
    has_odom |= c->topic == cfg_.odom_topic;
    has_cloud |= c->topic == cfg_.cloud_topic;
  }
  if (!has_odom) return Error{"the bag has no topic '" + cfg_.odom_topic + "' (odom_topic)", path};
  if (!has_cloud) return Error{"the bag has no topic '" + cfg_.cloud_topic + "' (cloud_topic)", path};
  it_ = view_->begin();
  return Ok{};
}

std::optional<Frame> RosBagFrames::pair() {
  while (!pending_.empty()) {
    Cloud& c = pending_.front();
    const PoseAtStamp pose = buffer_.poseAt(c.stamp, cfg_.future_limit_s);
    if (pose.kind == PoseAtStamp::Kind::Later) return std::nullopt;
    if (pose.kind == PoseAtStamp::Kind::Refused || c.stamp <= last_stamp_) {
      ++refused_;
      pending_.pop_front();
      continue;
    }
    Frame f;
    f.stamp_s = c.stamp;
    f.T_W_B = pose.T_W_B;
    const Eigen::Isometry3f T_B_S = cfg_.T_B_S.cast<float>();
    f.points_B.reserve(c.points_S.size());
    for (const Point3f& p : c.points_S) f.points_B.push_back(T_B_S * p);
    last_stamp_ = c.stamp;
    ++paired_;
    pending_.pop_front();
    return f;
  }
  return std::nullopt;
}

std::optional<Frame> RosBagFrames::next() {
  for (;;) {
    if (auto f = pair()) return f;
    if (it_ == view_->end()) {
      // The bag has ended: clouds still waiting for later odometry never get it.
      refused_ += pending_.size();
      pending_.clear();
      return std::nullopt;
    }
    const rosbag::MessageInstance m = *it_;  // a copy: the iterator reuses its instance
    ++it_;
    if (m.getTopic() == cfg_.odom_topic) {
      auto odom = m.instantiate<nav_msgs::Odometry>();
      if (!odom) continue;
      if (!time_) time_ = TimeBase::at(odom->header.stamp);
      ++odometry_;
      (void)buffer_.add(ros1::sampleOf(*odom, *time_));  // a bad sample is left out, as the node leaves it out
      continue;
    }
    std::optional<Result<DecodedCloud>> decoded;
    std_msgs::Header header;
    if (auto c2 = m.instantiate<sensor_msgs::PointCloud2>()) {
      header = c2->header;
      decoded = decodeCloud(ros1::viewOf(*c2));
    } else if (auto c1 = m.instantiate<sensor_msgs::PointCloud>()) {
      header = c1->header;
      decoded = ros1::decodeCloud1(*c1);
    } else {
      continue;
    }
    ++clouds_;
    // A cloud may come before the odometry of its stamp (a bag orders messages of one stamp by connection, not
    // as they were written): it sets the time origin as odometry would, and waits for that odometry.
    if (!time_) time_ = TimeBase::at(header.stamp);
    if (header.frame_id != cfg_.cloud_frame || !decoded->ok()) {
      ++refused_;
      continue;
    }
    pending_.push_back({time_->toNode(header.stamp), std::move(decoded->value().points)});
  }
}

Status RosBagWriter::create(const std::string& path, double period_s, double setpoint_rate_hz, SceneFn scene) {
  try {
    bag_.open(path, rosbag::bagmode::Write);
    bag_.setCompression(rosbag::compression::LZ4);
  } catch (const rosbag::BagException& e) {
    return Error{std::string("cannot write the bag: ") + e.what(), path};
  }
  period_s_ = period_s;
  rate_hz_ = setpoint_rate_hz;
  scene_ = std::move(scene);
  return Ok{};
}

SinkVerdict RosBagWriter::send(const Frame& frame, const planner::Step& step) {
  const ros::Time stamp = time_.toRos(frame.stamp_s);
  const planner::Trajectory& traj = step.command.trajectory;
  OdometrySample odom{frame.stamp_s, frame.T_W_B, traj.velocity(frame.stamp_s)};
  bag_.write("/odom", stamp, ros1::odometryOf(odom, time_, "world", "body"));
  tf2_msgs::TFMessage tf;
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = "world";
  t.child_frame_id = "body";
  t.transform.translation.x = frame.T_W_B.translation().x();
  t.transform.translation.y = frame.T_W_B.translation().y();
  t.transform.translation.z = frame.T_W_B.translation().z();
  const Eigen::Quaterniond q(frame.T_W_B.linear());
  t.transform.rotation.w = q.w();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  tf.transforms.push_back(t);
  bag_.write("/tf", stamp, tf);
  bag_.write("/cloud", stamp, ros1::cloudOf(frame.points_B, stamp, "body"));
  messages_ += 3;
  if (step.command.replanned) {
    ++trajectory_id_;
    bag_.write("/omnitopo/trajectory", stamp, ros1::pathOf(traj, frame.stamp_s, 0.0, 0.1, time_, "world"));
    ++messages_;
  }
  MarkerScene scene = baseScene(frame, traj, 0.0);
  if (scene_) scene_(frame, scene);
  bag_.write("/omnitopo/markers", stamp, ros1::markersOf(scene, time_, "world"));
  ++messages_;
  const int n = std::max(1, static_cast<int>(std::lround(period_s_ * rate_hz_)));
  for (int k = 0; k < n; ++k) {
    const double ts = frame.stamp_s + k / rate_hz_;
    Setpoint sp;
    sp.t_s = ts;
    sp.hover = step.command.finished;  // finished: a hold at the trajectory's end, as the node holds
    sp.p_W = sp.hover ? traj.endPosition() : traj.position(ts);
    sp.v_W = sp.hover ? Vec3::Zero() : traj.velocity(ts);
    sp.a_W = sp.hover ? Vec3::Zero() : traj.acceleration(ts);
    sp.trajectory_id = trajectory_id_;
    bag_.write("/omnitopo/position_cmd", time_.toRos(ts), ros1::positionCommandOf(sp, time_, "world"));
    bag_.write("/omnitopo/setpoint_raw", time_.toRos(ts), ros1::positionTargetOf(sp, time_));
    messages_ += 2;
  }
  return SinkVerdict::Continue;
}

}  // namespace

Result<std::unique_ptr<BagFrames>> BagFrames::open(const std::string& path, const EdgeConfig& cfg) {
  if (Status s = cfg.validate(); !s) return s.error();
  auto src = std::make_unique<RosBagFrames>(cfg);
  if (Status s = src->open(path); !s) return s.error();
  return std::unique_ptr<BagFrames>(std::move(src));
}

Result<std::unique_ptr<BagWriter>> BagWriter::create(const std::string& path, double period_s, double setpoint_rate_hz,
                                                     SceneFn scene) {
  if (!(period_s > 0.0) || !(setpoint_rate_hz > 0.0)) return Error{"period and rate must be positive", path};
  auto w = std::make_unique<RosBagWriter>();
  if (Status s = w->create(path, period_s, setpoint_rate_hz, std::move(scene)); !s) return s.error();
  return std::unique_ptr<BagWriter>(std::move(w));
}

}  // namespace omnitopo::harness
