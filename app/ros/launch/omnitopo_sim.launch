<!-- The node and the fake drone (the simulator behind ROS topics) on sim time, with rviz:
     ROS_PACKAGE_PATH=$PWD/app/ros roslaunch omnitopo omnitopo_sim.launch world:=$PWD/data/worlds/maze_6x6.yaml -->
<launch>
  <arg name="world" doc="a world YAML or a built-in world name"/>
  <arg name="seed" default="1"/>
  <arg name="rate_factor" default="1.0" doc="sim seconds per wall second"/>
  <arg name="rviz" default="true"/>
  <param name="/use_sim_time" value="true"/>
  <node name="fake_drone" pkg="omnitopo" type="fake_drone" output="screen">
    <param name="world" value="$(arg world)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="rate_factor" value="$(arg rate_factor)"/>
    <param name="tracking_lag_s" value="0.05"/>
  </node>
  <node name="omnitopo_node" pkg="omnitopo" type="omnitopo_node" output="screen">
    <param name="autostart" value="true"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="odometry_timeout_s" value="0.5"/>
    <param name="cloud_timeout_s" value="2.0"/>
    <rosparam param="bounds_min">[0.0, 0.0, 0.0]</rosparam>
    <rosparam param="bounds_max">[18.0, 18.0, 2.0]</rosparam>
  </node>
  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(find omnitopo)/rviz/omnitopo.rviz"/>
</launch>
