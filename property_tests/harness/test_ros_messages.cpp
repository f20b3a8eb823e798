// The messages generated from harness/ros/msg with Debian's gencpp are upstream's: same ROS md5sum (the
// values upstream's generated code carries: FUEL's / EGO-Planner's quadrotor_msgs/PositionCommand and mavros'
// mavros_msgs/PositionTarget), same type names, and setpoints convert field for field.

#include <gtest/gtest.h>

#include <mavros_msgs/PositionTarget.h>
#include <quadrotor_msgs/PositionCommand.h>
#include <ros/message_traits.h>

#include <cmath>

#include "omnitopo/harness/ros/conversions.h"

using namespace omnitopo;

TEST(RosMessages, md5sumsEqualUpstreams) {
  EXPECT_STREQ(ros::message_traits::MD5Sum<quadrotor_msgs::PositionCommand>::value(),
               "4712f0609ca29a79af79a35ca3e3967a");
  EXPECT_STREQ(ros::message_traits::DataType<quadrotor_msgs::PositionCommand>::value(),
               "quadrotor_msgs/PositionCommand");
  EXPECT_STREQ(ros::message_traits::MD5Sum<mavros_msgs::PositionTarget>::value(), "dedb0081aaf8cb20209737746bb49117");
  EXPECT_STREQ(ros::message_traits::DataType<mavros_msgs::PositionTarget>::value(), "mavros_msgs/PositionTarget");
}

TEST(RosMessages, setpointsConvertFieldForField) {
  harness::Setpoint sp;
  sp.t_s = 12.5;
  sp.p_W = Vec3(1, 2, 3);
  sp.v_W = Vec3(0.5, -0.5, 0);
  sp.a_W = Vec3(0, 0, -1);
  sp.trajectory_id = 7;
  const harness::ros1::TimeBase time{ros::Time(100, 0)};
  const auto cmd = harness::ros1::positionCommandOf(sp, time, "world");
  EXPECT_EQ(cmd.header.stamp, ros::Time(112, 500000000));
  EXPECT_EQ(cmd.header.frame_id, "world");
  EXPECT_EQ(cmd.position.y, 2.0);
  EXPECT_EQ(cmd.velocity.y, -0.5);
  EXPECT_EQ(cmd.acceleration.z, -1.0);
  EXPECT_EQ(cmd.trajectory_id, 7U);
  EXPECT_EQ(cmd.trajectory_flag, quadrotor_msgs::PositionCommand::TRAJECTORY_STATUS_READY);
  const auto tgt = harness::ros1::positionTargetOf(sp, time);
  EXPECT_EQ(tgt.coordinate_frame, mavros_msgs::PositionTarget::FRAME_LOCAL_NED);
  EXPECT_EQ(tgt.type_mask, mavros_msgs::PositionTarget::IGNORE_YAW_RATE);
  EXPECT_EQ(tgt.position.z, 3.0);
  EXPECT_EQ(tgt.acceleration_or_force.z, -1.0);
}

TEST(RosMessages, aCloudRoundTripsThroughPointCloud2) {
  std::vector<Point3f> pts = {Point3f(1, 2, 3), Point3f(-1, 0.5F, 4)};
  const auto msg = harness::ros1::cloudOf(pts, ros::Time(5, 0), "body");
  const auto d = harness::decodeCloud(harness::ros1::viewOf(msg));
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d.value().points.size(), 2U);
  EXPECT_EQ(d.value().points[1], pts[1]);
}
