# For ROS 2 users only (colcon build in a ROS 2 workspace); the vtt build does not read this file,
# it generates its own code from ../vtt_msgs/msg/*.idl (the DDS form of the same types).
cmake_minimum_required(VERSION 3.8)
project(vtt_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Interval.msg"
  "msg/StateBox.msg"
  "msg/PlanarBox.msg"
  "msg/FlatOutputBox.msg"
  "msg/TubeBox.msg"
  "msg/Tube.msg"
  "msg/StateEnclosure.msg"
  "msg/TimedStateBox.msg"
  "msg/Command.msg"
  "msg/StateStamped.msg"
  DEPENDENCIES builtin_interfaces std_msgs)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
