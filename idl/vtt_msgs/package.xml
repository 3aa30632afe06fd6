<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>vtt_msgs</name>
  <version>0.1.0</version>
  <description>
    Messages of vtt (validated trajectory tracking): interval boxes, the planner's tube, the
    plant's state enclosure and the tracker's validated command. Build it in a ROS 2 workspace
    to echo, record and plot vtt topics with the ROS 2 tools.
  </description>
  <maintainer email="vtt@example.invalid">vtt maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>

  <exec_depend>rosidl_default_runtime</exec_depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
