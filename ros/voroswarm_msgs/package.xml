<?xml version="1.0"?>
<package format="3">
  <name>voroswarm_msgs</name>
  <version>0.1.0</version>
  <description>Messages of the voroswarm distributed runtime (beacons, agent inputs, set-points), so that ROS 2 tools can echo and record them.</description>
  <maintainer email="voroswarm@example.org">voroswarm</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
