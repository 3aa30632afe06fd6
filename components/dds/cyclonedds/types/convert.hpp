#pragma once
// Internal to vtt::dds_cyclonedds_types: plain <-> idlc C struct conversions for every type,
// nested ones included, as overloads so that sequences convert through one template.
// Allocation rule: every pointer is stored in the wire struct as soon as it is allocated, and
// sequence buffers are zeroed, so a conversion that throws half way leaves a struct that
// dds_sample_free(..., DDS_FREE_CONTENTS) releases completely.
#include <dds/dds.h>

#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "builtin_interfaces/msg/Duration.h"
#include "builtin_interfaces/msg/Time.h"
#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"
#include "dds/messages/wire_checks.hpp"
#include "diagnostic_msgs/msg/DiagnosticArray.h"
#include "diagnostic_msgs/msg/DiagnosticStatus.h"
#include "diagnostic_msgs/msg/KeyValue.h"
#include "geometry_msgs/msg/Point.h"
#include "geometry_msgs/msg/Pose.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/Quaternion.h"
#include "geometry_msgs/msg/Twist.h"
#include "geometry_msgs/msg/TwistStamped.h"
#include "geometry_msgs/msg/Vector3.h"
#include "nav_msgs/msg/Path.h"
#include "rcl_interfaces/msg/Log.h"
#include "rmw_dds_common/msg/Gid.h"
#include "rmw_dds_common/msg/NodeEntitiesInfo.h"
#include "rmw_dds_common/msg/ParticipantEntitiesInfo.h"
#include "sensor_msgs/msg/CompressedImage.h"
#include "std_msgs/msg/ColorRGBA.h"
#include "std_msgs/msg/Header.h"
#include "visualization_msgs/msg/Marker.h"
#include "visualization_msgs/msg/MarkerArray.h"
#include "visualization_msgs/msg/MeshFile.h"
#include "visualization_msgs/msg/UVCoordinate.h"
#include "vtt_msgs/msg/Command.h"
#include "vtt_msgs/msg/FlatOutputBox.h"
#include "vtt_msgs/msg/Interval.h"
#include "vtt_msgs/msg/PlanarBox.h"
#include "vtt_msgs/msg/StateBox.h"
#include "vtt_msgs/msg/StateEnclosure.h"
#include "vtt_msgs/msg/StateStamped.h"
#include "vtt_msgs/msg/TimedStateBox.h"
#include "vtt_msgs/msg/Tube.h"
#include "vtt_msgs/msg/TubeBox.h"

namespace vtt::dds::cyclonedds::detail {

// builtin_interfaces
void to_wire(const msg::Time& in, builtin_interfaces_msg_dds__Time_& out);
void from_wire(const builtin_interfaces_msg_dds__Time_& in, msg::Time& out);
void to_wire(const msg::Duration& in, builtin_interfaces_msg_dds__Duration_& out);
void from_wire(const builtin_interfaces_msg_dds__Duration_& in, msg::Duration& out);
// std_msgs
void to_wire(const msg::Header& in, std_msgs_msg_dds__Header_& out);
void from_wire(const std_msgs_msg_dds__Header_& in, msg::Header& out);
void to_wire(const msg::ColorRGBA& in, std_msgs_msg_dds__ColorRGBA_& out);
void from_wire(const std_msgs_msg_dds__ColorRGBA_& in, msg::ColorRGBA& out);
// geometry_msgs
void to_wire(const msg::Point& in, geometry_msgs_msg_dds__Point_& out);
void from_wire(const geometry_msgs_msg_dds__Point_& in, msg::Point& out);
void to_wire(const msg::Vector3& in, geometry_msgs_msg_dds__Vector3_& out);
void from_wire(const geometry_msgs_msg_dds__Vector3_& in, msg::Vector3& out);
void to_wire(const msg::Quaternion& in, geometry_msgs_msg_dds__Quaternion_& out);
void from_wire(const geometry_msgs_msg_dds__Quaternion_& in, msg::Quaternion& out);
void to_wire(const msg::Pose& in, geometry_msgs_msg_dds__Pose_& out);
void from_wire(const geometry_msgs_msg_dds__Pose_& in, msg::Pose& out);
void to_wire(const msg::PoseStamped& in, geometry_msgs_msg_dds__PoseStamped_& out);
void from_wire(const geometry_msgs_msg_dds__PoseStamped_& in, msg::PoseStamped& out);
void to_wire(const msg::Twist& in, geometry_msgs_msg_dds__Twist_& out);
void from_wire(const geometry_msgs_msg_dds__Twist_& in, msg::Twist& out);
void to_wire(const msg::TwistStamped& in, geometry_msgs_msg_dds__TwistStamped_& out);
void from_wire(const geometry_msgs_msg_dds__TwistStamped_& in, msg::TwistStamped& out);
// nav_msgs
void to_wire(const msg::Path& in, nav_msgs_msg_dds__Path_& out);
void from_wire(const nav_msgs_msg_dds__Path_& in, msg::Path& out);
// sensor_msgs
void to_wire(const msg::CompressedImage& in, sensor_msgs_msg_dds__CompressedImage_& out);
void from_wire(const sensor_msgs_msg_dds__CompressedImage_& in, msg::CompressedImage& out);
// visualization_msgs
void to_wire(const msg::UVCoordinate& in, visualization_msgs_msg_dds__UVCoordinate_& out);
void from_wire(const visualization_msgs_msg_dds__UVCoordinate_& in, msg::UVCoordinate& out);
void to_wire(const msg::MeshFile& in, visualization_msgs_msg_dds__MeshFile_& out);
void from_wire(const visualization_msgs_msg_dds__MeshFile_& in, msg::MeshFile& out);
void to_wire(const msg::Marker& in, visualization_msgs_msg_dds__Marker_& out);
void from_wire(const visualization_msgs_msg_dds__Marker_& in, msg::Marker& out);
void to_wire(const msg::MarkerArray& in, visualization_msgs_msg_dds__MarkerArray_& out);
void from_wire(const visualization_msgs_msg_dds__MarkerArray_& in, msg::MarkerArray& out);
// diagnostic_msgs
void to_wire(const msg::KeyValue& in, diagnostic_msgs_msg_dds__KeyValue_& out);
void from_wire(const diagnostic_msgs_msg_dds__KeyValue_& in, msg::KeyValue& out);
void to_wire(const msg::DiagnosticStatus& in, diagnostic_msgs_msg_dds__DiagnosticStatus_& out);
void from_wire(const diagnostic_msgs_msg_dds__DiagnosticStatus_& in, msg::DiagnosticStatus& out);
void to_wire(const msg::DiagnosticArray& in, diagnostic_msgs_msg_dds__DiagnosticArray_& out);
void from_wire(const diagnostic_msgs_msg_dds__DiagnosticArray_& in, msg::DiagnosticArray& out);
// rcl_interfaces
void to_wire(const msg::Log& in, rcl_interfaces_msg_dds__Log_& out);
void from_wire(const rcl_interfaces_msg_dds__Log_& in, msg::Log& out);
// rmw_dds_common
void to_wire(const msg::Gid& in, rmw_dds_common_msg_dds__Gid_& out);
void from_wire(const rmw_dds_common_msg_dds__Gid_& in, msg::Gid& out);
void to_wire(const msg::NodeEntitiesInfo& in, rmw_dds_common_msg_dds__NodeEntitiesInfo_& out);
void from_wire(const rmw_dds_common_msg_dds__NodeEntitiesInfo_& in, msg::NodeEntitiesInfo& out);
void to_wire(const msg::ParticipantEntitiesInfo& in,
             rmw_dds_common_msg_dds__ParticipantEntitiesInfo_& out);
void from_wire(const rmw_dds_common_msg_dds__ParticipantEntitiesInfo_& in,
               msg::ParticipantEntitiesInfo& out);
// vtt_msgs
void to_wire(const msg::Interval& in, vtt_msgs_msg_dds__Interval_& out);
void from_wire(const vtt_msgs_msg_dds__Interval_& in, msg::Interval& out);
void to_wire(const msg::StateBox& in, vtt_msgs_msg_dds__StateBox_& out);
void from_wire(const vtt_msgs_msg_dds__StateBox_& in, msg::StateBox& out);
void to_wire(const msg::PlanarBox& in, vtt_msgs_msg_dds__PlanarBox_& out);
void from_wire(const vtt_msgs_msg_dds__PlanarBox_& in, msg::PlanarBox& out);
void to_wire(const msg::FlatOutputBox& in, vtt_msgs_msg_dds__FlatOutputBox_& out);
void from_wire(const vtt_msgs_msg_dds__FlatOutputBox_& in, msg::FlatOutputBox& out);
void to_wire(const msg::TubeBox& in, vtt_msgs_msg_dds__TubeBox_& out);
void from_wire(const vtt_msgs_msg_dds__TubeBox_& in, msg::TubeBox& out);
void to_wire(const msg::Tube& in, vtt_msgs_msg_dds__Tube_& out);
void from_wire(const vtt_msgs_msg_dds__Tube_& in, msg::Tube& out);
void to_wire(const msg::StateEnclosure& in, vtt_msgs_msg_dds__StateEnclosure_& out);
void from_wire(const vtt_msgs_msg_dds__StateEnclosure_& in, msg::StateEnclosure& out);
void to_wire(const msg::TimedStateBox& in, vtt_msgs_msg_dds__TimedStateBox_& out);
void from_wire(const vtt_msgs_msg_dds__TimedStateBox_& in, msg::TimedStateBox& out);
void to_wire(const msg::Command& in, vtt_msgs_msg_dds__Command_& out);
void from_wire(const vtt_msgs_msg_dds__Command_& in, msg::Command& out);
void to_wire(const msg::StateStamped& in, vtt_msgs_msg_dds__StateStamped_& out);
void from_wire(const vtt_msgs_msg_dds__StateStamped_& in, msg::StateStamped& out);

/// A dds_string_dup copy of `value` (checked: no NUL inside).
inline char* to_wire_string(std::string_view field, const std::string& value) {
  msg::check_wire_string(field, value);
  return dds_string_dup(value.c_str());
}

/// Cyclone leaves an unset string NULL; it reads as empty.
inline std::string from_wire_string(const char* value) {
  return value == nullptr ? std::string() : std::string(value);
}

/// Copies a bounded string into idlc's char[N + 1] array; throws if it does not fit.
template <std::size_t N>
void to_wire_bounded(std::string_view field, const std::string& value, char (&out)[N]) {
  msg::check_wire_string(field, value, N - 1);
  std::memcpy(out, value.c_str(), value.size() + 1);
}

/// Allocates `seq` with `size` zeroed elements (nothing for an empty sequence).
template <class Seq>
void allocate(std::string_view field, std::size_t size, Seq& seq) {
  msg::check_wire_sequence(field, size);
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  seq = Seq{};
  if (size == 0) {
    return;
  }
  seq._buffer = static_cast<Element*>(dds_alloc(size * sizeof(Element)));
  std::memset(static_cast<void*>(seq._buffer), 0, size * sizeof(Element));
  seq._maximum = static_cast<std::uint32_t>(size);
  seq._length = static_cast<std::uint32_t>(size);
  seq._release = true;
}

template <class Plain, class Seq>
void to_wire(std::string_view field, const std::vector<Plain>& in, Seq& out) {
  allocate(field, in.size(), out);
  for (std::size_t i = 0; i < in.size(); ++i) {
    if constexpr (std::is_arithmetic_v<Plain>) {
      out._buffer[i] = in[i];
    } else {
      to_wire(in[i], out._buffer[i]);
    }
  }
}

template <class Seq, class Plain>
void from_wire(const Seq& in, std::vector<Plain>& out) {
  out.resize(in._length);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if constexpr (std::is_arithmetic_v<Plain>) {
      out[i] = in._buffer[i];
    } else {
      from_wire(in._buffer[i], out[i]);
    }
  }
}

}  // namespace vtt::dds::cyclonedds::detail
