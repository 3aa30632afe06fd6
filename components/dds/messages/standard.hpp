#pragma once
/// Plain C++ mirrors of the standard ROS 2 message types vtt puts on the wire, field for field as
/// in ROS 2 Jazzy (ros2-wire-types.idl). They carry no middleware types, so nodes and tests can
/// build and inspect messages without any DDS header; each backend converts them to its
/// generated IDL types at the edge.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vtt::msg {

// builtin_interfaces
struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  friend bool operator==(const Time&, const Time&) = default;
};
struct Duration {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  friend bool operator==(const Duration&, const Duration&) = default;
};

// std_msgs
struct Header {
  Time stamp;
  std::string frame_id;
  friend bool operator==(const Header&, const Header&) = default;
};
struct ColorRGBA {
  float r = 0, g = 0, b = 0, a = 0;
  friend bool operator==(const ColorRGBA&, const ColorRGBA&) = default;
};

// geometry_msgs
struct Point {
  double x = 0, y = 0, z = 0;
  friend bool operator==(const Point&, const Point&) = default;
};
struct Vector3 {
  double x = 0, y = 0, z = 0;
  friend bool operator==(const Vector3&, const Vector3&) = default;
};
struct Quaternion {
  double x = 0, y = 0, z = 0, w = 1;
  friend bool operator==(const Quaternion&, const Quaternion&) = default;
};
struct Pose {
  Point position;
  Quaternion orientation;
  friend bool operator==(const Pose&, const Pose&) = default;
};
struct PoseStamped {
  Header header;
  Pose pose;
  friend bool operator==(const PoseStamped&, const PoseStamped&) = default;
};
struct Twist {
  Vector3 linear;
  Vector3 angular;
  friend bool operator==(const Twist&, const Twist&) = default;
};
struct TwistStamped {
  Header header;
  Twist twist;
  friend bool operator==(const TwistStamped&, const TwistStamped&) = default;
};

// nav_msgs
struct Path {
  Header header;
  std::vector<PoseStamped> poses;
  friend bool operator==(const Path&, const Path&) = default;
};

// sensor_msgs (only as a member of Marker)
struct CompressedImage {
  Header header;
  std::string format;
  std::vector<std::uint8_t> data;
  friend bool operator==(const CompressedImage&, const CompressedImage&) = default;
};

// visualization_msgs
struct UVCoordinate {
  float u = 0, v = 0;
  friend bool operator==(const UVCoordinate&, const UVCoordinate&) = default;
};
struct MeshFile {
  std::string filename;
  std::vector<std::uint8_t> data;
  friend bool operator==(const MeshFile&, const MeshFile&) = default;
};
struct Marker {
  // Marker.type and Marker.action values, as in visualization_msgs/Marker.msg.
  static constexpr std::int32_t kCube = 1;
  static constexpr std::int32_t kSphere = 2;
  static constexpr std::int32_t kLineStrip = 4;
  static constexpr std::int32_t kLineList = 5;
  static constexpr std::int32_t kCubeList = 6;
  static constexpr std::int32_t kSphereList = 7;
  static constexpr std::int32_t kPoints = 8;
  static constexpr std::int32_t kTextViewFacing = 9;
  static constexpr std::int32_t kAdd = 0;
  static constexpr std::int32_t kDelete = 2;
  static constexpr std::int32_t kDeleteAll = 3;

  Header header;
  std::string ns;
  std::int32_t id = 0;
  std::int32_t type = 0;
  std::int32_t action = 0;
  Pose pose;
  Vector3 scale;
  ColorRGBA color;
  Duration lifetime;
  bool frame_locked = false;
  std::vector<Point> points;
  std::vector<ColorRGBA> colors;
  std::string texture_resource;
  CompressedImage texture;
  std::vector<UVCoordinate> uv_coordinates;
  std::string text;
  std::string mesh_resource;
  MeshFile mesh_file;
  bool mesh_use_embedded_materials = false;
  friend bool operator==(const Marker&, const Marker&) = default;
};
struct MarkerArray {
  std::vector<Marker> markers;
  friend bool operator==(const MarkerArray&, const MarkerArray&) = default;
};

// diagnostic_msgs
struct KeyValue {
  std::string key;
  std::string value;
  friend bool operator==(const KeyValue&, const KeyValue&) = default;
};
struct DiagnosticStatus {
  static constexpr std::uint8_t kOk = 0;
  static constexpr std::uint8_t kWarn = 1;
  static constexpr std::uint8_t kError = 2;
  static constexpr std::uint8_t kStale = 3;
  std::uint8_t level = kOk;
  std::string name;
  std::string message;
  std::string hardware_id;
  std::vector<KeyValue> values;
  friend bool operator==(const DiagnosticStatus&, const DiagnosticStatus&) = default;
};
struct DiagnosticArray {
  Header header;
  std::vector<DiagnosticStatus> status;
  friend bool operator==(const DiagnosticArray&, const DiagnosticArray&) = default;
};

// rcl_interfaces: a node's log record, as every ROS 2 node publishes it on /rosout.
struct Log {
  // Log.level values, as in rcl_interfaces/msg/Log.msg (rcutils' severities).
  static constexpr std::uint8_t kDebug = 10;
  static constexpr std::uint8_t kInfo = 20;
  static constexpr std::uint8_t kWarn = 30;
  static constexpr std::uint8_t kError = 40;
  static constexpr std::uint8_t kFatal = 50;
  Time stamp;
  std::uint8_t level = kInfo;
  std::string name;  ///< the logger: "tracker", "robot1.tracker"
  std::string msg;
  std::string file;
  std::string function;
  std::uint32_t line = 0;
  friend bool operator==(const Log&, const Log&) = default;
};

// rmw_dds_common: the graph information ROS 2 tools read from ros_discovery_info.
struct Gid {
  std::array<std::uint8_t, 16> data{};
  friend bool operator==(const Gid&, const Gid&) = default;
};
struct NodeEntitiesInfo {
  std::string node_namespace;  // bounded to 256 characters on the wire
  std::string node_name;       // bounded to 256 characters on the wire
  std::vector<Gid> reader_gid_seq;
  std::vector<Gid> writer_gid_seq;
  friend bool operator==(const NodeEntitiesInfo&, const NodeEntitiesInfo&) = default;
};
struct ParticipantEntitiesInfo {
  Gid gid;
  std::vector<NodeEntitiesInfo> node_entities_info_seq;
  friend bool operator==(const ParticipantEntitiesInfo&, const ParticipantEntitiesInfo&) = default;
};

}  // namespace vtt::msg
