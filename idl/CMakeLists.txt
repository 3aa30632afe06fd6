# The wire IDL (one file per type, ROS 2 form pkg::msg::dds_::T_, @final, keyless) and the code
# generated from it at build time: vtt::msgs_fastdds (fastddsgen) and vtt::msgs_cyclonedds
# (idlc). vtt_msgs/ is also a ROS 2 interface package (package.xml, msg/*.msg) for ROS users.
include(VttIdl)

set(VTT_IDL_TYPES
  builtin_interfaces/msg/Time
  builtin_interfaces/msg/Duration
  std_msgs/msg/Header
  std_msgs/msg/ColorRGBA
  geometry_msgs/msg/Point
  geometry_msgs/msg/Vector3
  geometry_msgs/msg/Quaternion
  geometry_msgs/msg/Pose
  geometry_msgs/msg/PoseStamped
  geometry_msgs/msg/Twist
  geometry_msgs/msg/TwistStamped
  geometry_msgs/msg/PoseWithCovariance
  geometry_msgs/msg/PoseWithCovarianceStamped
  geometry_msgs/msg/TwistWithCovariance
  geometry_msgs/msg/Transform
  geometry_msgs/msg/TransformStamped
  nav_msgs/msg/Path
  nav_msgs/msg/MapMetaData
  nav_msgs/msg/OccupancyGrid
  nav_msgs/msg/Odometry
  tf2_msgs/msg/TFMessage
  sensor_msgs/msg/CompressedImage
  visualization_msgs/msg/UVCoordinate
  visualization_msgs/msg/MeshFile
  visualization_msgs/msg/Marker
  visualization_msgs/msg/MarkerArray
  diagnostic_msgs/msg/KeyValue
  diagnostic_msgs/msg/DiagnosticStatus
  diagnostic_msgs/msg/DiagnosticArray
  rcl_interfaces/msg/Log
  rmw_dds_common/msg/Gid
  rmw_dds_common/msg/NodeEntitiesInfo
  rmw_dds_common/msg/ParticipantEntitiesInfo
  vtt_msgs/msg/Interval
  vtt_msgs/msg/StateBox
  vtt_msgs/msg/PlanarBox
  vtt_msgs/msg/FlatOutputBox
  vtt_msgs/msg/TubeBox
  vtt_msgs/msg/Tube
  vtt_msgs/msg/StateEnclosure
  vtt_msgs/msg/TimedStateBox
  vtt_msgs/msg/Command
  vtt_msgs/msg/StateStamped)
# The types that are topics of their own (the rest are only nested in them): each vendor's type
# support and the transport are instantiated for these.
set(VTT_IDL_TOPIC_TYPES
  geometry_msgs/msg/PoseStamped
  geometry_msgs/msg/Twist
  geometry_msgs/msg/TwistStamped
  geometry_msgs/msg/PoseWithCovarianceStamped
  nav_msgs/msg/Path
  nav_msgs/msg/OccupancyGrid
  nav_msgs/msg/Odometry
  tf2_msgs/msg/TFMessage
  visualization_msgs/msg/MarkerArray
  diagnostic_msgs/msg/DiagnosticArray
  rcl_interfaces/msg/Log
  rmw_dds_common/msg/ParticipantEntitiesInfo
  vtt_msgs/msg/Tube
  vtt_msgs/msg/StateEnclosure
  vtt_msgs/msg/Command
  vtt_msgs/msg/StateStamped)
# Used by the generated message code (tools/cmake/VttIdl.cmake) and by the .msg <-> IDL
# conformance test (tests/unit/dds/messages).
set(VTT_IDL_TYPES "${VTT_IDL_TYPES}" PARENT_SCOPE)
set(VTT_IDL_TOPIC_TYPES "${VTT_IDL_TOPIC_TYPES}" PARENT_SCOPE)
set(VTT_IDL_ROOT "${CMAKE_CURRENT_SOURCE_DIR}" PARENT_SCOPE)

vtt_idl_generate(
  FASTDDS_TARGET vtt_msgs_fastdds
  CYCLONEDDS_TARGET vtt_msgs_cyclonedds
  ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  TYPES ${VTT_IDL_TYPES})
