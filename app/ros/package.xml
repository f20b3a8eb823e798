<?xml version="1.0"?>
<!-- Only so that roslaunch finds the launch files and scripts/: ROS_PACKAGE_PATH=$PWD/app/ros. The project is
     built with CMake (ci/build.sh), not catkin. -->
<package format="2">
  <name>omnitopo</name>
  <version>0.1.0</version>
  <description>omnitopo_node and fake_drone: UAV exploration on a sparse topological map</description>
  <maintainer email="omnitopo@example.invalid">omnitopo</maintainer>
  <license>see the repository</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
