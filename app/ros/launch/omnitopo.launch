<!-- omnitopo_node on a real drone. Remap odom and cloud to the drone's topics, and the node's setpoints to the
     controller: px4ctrl or a trajectory server takes ~position_cmd (quadrotor_msgs/PositionCommand), PX4 through
     MAVROS takes ~setpoint_raw on /mavros/setpoint_raw/local (mavros_msgs/PositionTarget).
     ROS_PACKAGE_PATH=$PWD/app/ros roslaunch omnitopo omnitopo.launch odom:=/vins/odometry cloud:=/d2depth/cloud
     (scripts/ runs the release build; OMNITOPO_BIN=FOLDER another) -->
<launch>
  <arg name="odom" default="/odom"/>
  <arg name="cloud" default="/cloud"/>
  <arg name="cloud_type" default="PointCloud2"/>
  <arg name="cloud_frame" default="body"/>
  <arg name="world_frame" default="world"/>
  <arg name="planner_config" default=""/>
  <arg name="mavros" default="false" doc="also send setpoints to /mavros/setpoint_raw/local"/>
  <node name="omnitopo_node" pkg="omnitopo" type="omnitopo_node" output="screen" required="true">
    <remap from="odom" to="$(arg odom)"/>
    <remap from="cloud" to="$(arg cloud)"/>
    <remap if="$(arg mavros)" from="~setpoint_raw" to="/mavros/setpoint_raw/local"/>
    <param name="cloud_type" value="$(arg cloud_type)"/>
    <param name="cloud_frame" value="$(arg cloud_frame)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="planner_config" value="$(arg planner_config)"/>
    <!-- The sensor's frame in the body frame: x y z qx qy qz qw. -->
    <rosparam param="extrinsic">[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]</rosparam>
    <rosparam param="bounds_min">[-20.0, -20.0, 0.3]</rosparam>
    <rosparam param="bounds_max">[20.0, 20.0, 2.0]</rosparam>
    <param name="setpoint_rate_hz" value="50"/>
    <param name="odometry_timeout_s" value="0.1"/>
    <param name="cloud_timeout_s" value="1.0"/>
    <param name="autostart" value="false"/>
  </node>
</launch>
