#pragma once
// Internal to vtt::dds_fastdds_types: plain <-> generated conversions for every type, nested ones
// included, as overloads so that sequences and nested structs convert through one template.
#include <cstddef>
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

namespace vtt::dds::fastdds::detail {

// builtin_interfaces
void to_wire(const msg::Time& in, ::builtin_interfaces::msg::dds_::Time_& out);
void from_wire(const ::builtin_interfaces::msg::dds_::Time_& in, msg::Time& out);
void to_wire(const msg::Duration& in, ::builtin_interfaces::msg::dds_::Duration_& out);
void from_wire(const ::builtin_interfaces::msg::dds_::Duration_& in, msg::Duration& out);
// std_msgs
void to_wire(const msg::Header& in, ::std_msgs::msg::dds_::Header_& out);
void from_wire(const ::std_msgs::msg::dds_::Header_& in, msg::Header& out);
void to_wire(const msg::ColorRGBA& in, ::std_msgs::msg::dds_::ColorRGBA_& out);
void from_wire(const ::std_msgs::msg::dds_::ColorRGBA_& in, msg::ColorRGBA& out);
// geometry_msgs
void to_wire(const msg::Point& in, ::geometry_msgs::msg::dds_::Point_& out);
void from_wire(const ::geometry_msgs::msg::dds_::Point_& in, msg::Point& out);
void to_wire(const msg::Vector3& in, ::geometry_msgs::msg::dds_::Vector3_& out);
void from_wire(const ::geometry_msgs::msg::dds_::Vector3_& in, msg::Vector3& out);
void to_wire(const msg::Quaternion& in, ::geometry_msgs::msg::dds_::Quaternion_& out);
void from_wire(const ::geometry_msgs::msg::dds_::Quaternion_& in, msg::Quaternion& out);
void to_wire(const msg::Pose& in, ::geometry_msgs::msg::dds_::Pose_& out);
void from_wire(const ::geometry_msgs::msg::dds_::Pose_& in, msg::Pose& out);
void to_wire(const msg::PoseStamped& in, ::geometry_msgs::msg::dds_::PoseStamped_& out);
void from_wire(const ::geometry_msgs::msg::dds_::PoseStamped_& in, msg::PoseStamped& out);
void to_wire(const msg::Twist& in, ::geometry_msgs::msg::dds_::Twist_& out);
void from_wire(const ::geometry_msgs::msg::dds_::Twist_& in, msg::Twist& out);
void to_wire(const msg::TwistStamped& in, ::geometry_msgs::msg::dds_::TwistStamped_& out);
void from_wire(const ::geometry_msgs::msg::dds_::TwistStamped_& in, msg::TwistStamped& out);
// nav_msgs
void to_wire(const msg::Path& in, ::nav_msgs::msg::dds_::Path_& out);
void from_wire(const ::nav_msgs::msg::dds_::Path_& in, msg::Path& out);
// sensor_msgs
void to_wire(const msg::CompressedImage& in, ::sensor_msgs::msg::dds_::CompressedImage_& out);
void from_wire(const ::sensor_msgs::msg::dds_::CompressedImage_& in, msg::CompressedImage& out);
// visualization_msgs
void to_wire(const msg::UVCoordinate& in, ::visualization_msgs::msg::dds_::UVCoordinate_& out);
void from_wire(const ::visualization_msgs::msg::dds_::UVCoordinate_& in, msg::UVCoordinate& out);
void to_wire(const msg::MeshFile& in, ::visualization_msgs::msg::dds_::MeshFile_& out);
void from_wire(const ::visualization_msgs::msg::dds_::MeshFile_& in, msg::MeshFile& out);
void to_wire(const msg::Marker& in, ::visualization_msgs::msg::dds_::Marker_& out);
void from_wire(const ::visualization_msgs::msg::dds_::Marker_& in, msg::Marker& out);
void to_wire(const msg::MarkerArray& in, ::visualization_msgs::msg::dds_::MarkerArray_& out);
void from_wire(const ::visualization_msgs::msg::dds_::MarkerArray_& in, msg::MarkerArray& out);
// diagnostic_msgs
void to_wire(const msg::KeyValue& in, ::diagnostic_msgs::msg::dds_::KeyValue_& out);
void from_wire(const ::diagnostic_msgs::msg::dds_::KeyValue_& in, msg::KeyValue& out);
void to_wire(const msg::DiagnosticStatus& in, ::diagnostic_msgs::msg::dds_::DiagnosticStatus_& out);
void from_wire(const ::diagnostic_msgs::msg::dds_::DiagnosticStatus_& in,
               msg::DiagnosticStatus& out);
void to_wire(const msg::DiagnosticArray& in, ::diagnostic_msgs::msg::dds_::DiagnosticArray_& out);
void from_wire(const ::diagnostic_msgs::msg::dds_::DiagnosticArray_& in, msg::DiagnosticArray& out);
// rcl_interfaces
void to_wire(const msg::Log& in, ::rcl_interfaces::msg::dds_::Log_& out);
void from_wire(const ::rcl_interfaces::msg::dds_::Log_& in, msg::Log& out);
// rmw_dds_common
void to_wire(const msg::Gid& in, ::rmw_dds_common::msg::dds_::Gid_& out);
void from_wire(const ::rmw_dds_common::msg::dds_::Gid_& in, msg::Gid& out);
void to_wire(const msg::NodeEntitiesInfo& in, ::rmw_dds_common::msg::dds_::NodeEntitiesInfo_& out);
void from_wire(const ::rmw_dds_common::msg::dds_::NodeEntitiesInfo_& in,
               msg::NodeEntitiesInfo& out);
void to_wire(const msg::ParticipantEntitiesInfo& in,
             ::rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_& out);
void from_wire(const ::rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_& in,
               msg::ParticipantEntitiesInfo& out);
// vtt_msgs
void to_wire(const msg::Interval& in, ::vtt_msgs::msg::dds_::Interval_& out);
void from_wire(const ::vtt_msgs::msg::dds_::Interval_& in, msg::Interval& out);
void to_wire(const msg::StateBox& in, ::vtt_msgs::msg::dds_::StateBox_& out);
void from_wire(const ::vtt_msgs::msg::dds_::StateBox_& in, msg::StateBox& out);
void to_wire(const msg::PlanarBox& in, ::vtt_msgs::msg::dds_::PlanarBox_& out);
void from_wire(const ::vtt_msgs::msg::dds_::PlanarBox_& in, msg::PlanarBox& out);
void to_wire(const msg::FlatOutputBox& in, ::vtt_msgs::msg::dds_::FlatOutputBox_& out);
void from_wire(const ::vtt_msgs::msg::dds_::FlatOutputBox_& in, msg::FlatOutputBox& out);
void to_wire(const msg::TubeBox& in, ::vtt_msgs::msg::dds_::TubeBox_& out);
void from_wire(const ::vtt_msgs::msg::dds_::TubeBox_& in, msg::TubeBox& out);
void to_wire(const msg::Tube& in, ::vtt_msgs::msg::dds_::Tube_& out);
void from_wire(const ::vtt_msgs::msg::dds_::Tube_& in, msg::Tube& out);
void to_wire(const msg::StateEnclosure& in, ::vtt_msgs::msg::dds_::StateEnclosure_& out);
void from_wire(const ::vtt_msgs::msg::dds_::StateEnclosure_& in, msg::StateEnclosure& out);
void to_wire(const msg::TimedStateBox& in, ::vtt_msgs::msg::dds_::TimedStateBox_& out);
void from_wire(const ::vtt_msgs::msg::dds_::TimedStateBox_& in, msg::TimedStateBox& out);
void to_wire(const msg::Command& in, ::vtt_msgs::msg::dds_::Command_& out);
void from_wire(const ::vtt_msgs::msg::dds_::Command_& in, msg::Command& out);
void to_wire(const msg::StateStamped& in, ::vtt_msgs::msg::dds_::StateStamped_& out);
void from_wire(const ::vtt_msgs::msg::dds_::StateStamped_& in, msg::StateStamped& out);

template <class Plain, class Wire>
void to_wire(const std::vector<Plain>& in, std::vector<Wire>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    to_wire(in[i], out[i]);
  }
}

template <class Wire, class Plain>
void from_wire(const std::vector<Wire>& in, std::vector<Plain>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    from_wire(in[i], out[i]);
  }
}

}  // namespace vtt::dds::fastdds::detail
