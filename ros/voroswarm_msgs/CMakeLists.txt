# A ROS 2 package (colcon build) of voroswarm's own messages; not part of voroswarm's build.
cmake_minimum_required(VERSION 3.8)
project(voroswarm_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME} "msg/Beacon.msg" "msg/Obstacle.msg" "msg/Gaussian.msg" "msg/DensityUpdate.msg" "msg/Detection.msg" "msg/AgentInput.msg" "msg/SetPoint.msg" DEPENDENCIES std_msgs geometry_msgs)
ament_package()
