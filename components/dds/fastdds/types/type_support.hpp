#pragma once
/// Fast DDS type support for every top-level vtt message: the generated wire type, its
/// PubSubType (the TopicDataType to register) and the conversions between the plain structs of
/// dds/messages/ and the generated classes. Only the Fast DDS backend uses this header.
///
/// The generated classes are only forward-declared here; include "dds/fastdds/types/wire.hpp"
/// (needs the generated include directory, i.e. linking vtt::dds_fastdds_types) to instantiate
/// them. Each PubSubType's getName() is MessageTraits<T>::kDdsName ("pkg::msg::dds_::T_").
#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace geometry_msgs::msg::dds_ {
class PoseStamped_;
class PoseStamped_PubSubType;
class Twist_;
class Twist_PubSubType;
class TwistStamped_;
class TwistStamped_PubSubType;
}  // namespace geometry_msgs::msg::dds_
namespace nav_msgs::msg::dds_ {
class Path_;
class Path_PubSubType;
}  // namespace nav_msgs::msg::dds_
namespace visualization_msgs::msg::dds_ {
class MarkerArray_;
class MarkerArray_PubSubType;
}  // namespace visualization_msgs::msg::dds_
namespace diagnostic_msgs::msg::dds_ {
class DiagnosticArray_;
class DiagnosticArray_PubSubType;
}  // namespace diagnostic_msgs::msg::dds_
namespace rcl_interfaces::msg::dds_ {
class Log_;
class Log_PubSubType;
}  // namespace rcl_interfaces::msg::dds_
namespace rmw_dds_common::msg::dds_ {
class ParticipantEntitiesInfo_;
class ParticipantEntitiesInfo_PubSubType;
}  // namespace rmw_dds_common::msg::dds_
namespace vtt_msgs::msg::dds_ {
class Tube_;
class Tube_PubSubType;
class StateEnclosure_;
class StateEnclosure_PubSubType;
class Command_;
class Command_PubSubType;
class StateStamped_;
class StateStamped_PubSubType;
}  // namespace vtt_msgs::msg::dds_

namespace vtt::dds::fastdds {

/// TypeSupport<T>: `Wire` (generated class), `PubSubType` (generated TopicDataType),
/// `to_wire(plain, wire)` overwrites every field of `wire`; `from_wire(wire, plain)` overwrites
/// every field of `plain`. to_wire throws std::length_error when a bounded string is too long
/// (e.g. NodeEntitiesInfo.node_name > 256 characters) instead of truncating it.
template <class T>
struct TypeSupport;

template <>
struct TypeSupport<msg::PoseStamped> {
  using Wire = ::geometry_msgs::msg::dds_::PoseStamped_;
  using PubSubType = ::geometry_msgs::msg::dds_::PoseStamped_PubSubType;
  static void to_wire(const msg::PoseStamped& in, Wire& out);
  static void from_wire(const Wire& in, msg::PoseStamped& out);
};

template <>
struct TypeSupport<msg::Twist> {
  using Wire = ::geometry_msgs::msg::dds_::Twist_;
  using PubSubType = ::geometry_msgs::msg::dds_::Twist_PubSubType;
  static void to_wire(const msg::Twist& in, Wire& out);
  static void from_wire(const Wire& in, msg::Twist& out);
};

template <>
struct TypeSupport<msg::TwistStamped> {
  using Wire = ::geometry_msgs::msg::dds_::TwistStamped_;
  using PubSubType = ::geometry_msgs::msg::dds_::TwistStamped_PubSubType;
  static void to_wire(const msg::TwistStamped& in, Wire& out);
  static void from_wire(const Wire& in, msg::TwistStamped& out);
};

template <>
struct TypeSupport<msg::Path> {
  using Wire = ::nav_msgs::msg::dds_::Path_;
  using PubSubType = ::nav_msgs::msg::dds_::Path_PubSubType;
  static void to_wire(const msg::Path& in, Wire& out);
  static void from_wire(const Wire& in, msg::Path& out);
};

template <>
struct TypeSupport<msg::MarkerArray> {
  using Wire = ::visualization_msgs::msg::dds_::MarkerArray_;
  using PubSubType = ::visualization_msgs::msg::dds_::MarkerArray_PubSubType;
  static void to_wire(const msg::MarkerArray& in, Wire& out);
  static void from_wire(const Wire& in, msg::MarkerArray& out);
};

template <>
struct TypeSupport<msg::DiagnosticArray> {
  using Wire = ::diagnostic_msgs::msg::dds_::DiagnosticArray_;
  using PubSubType = ::diagnostic_msgs::msg::dds_::DiagnosticArray_PubSubType;
  static void to_wire(const msg::DiagnosticArray& in, Wire& out);
  static void from_wire(const Wire& in, msg::DiagnosticArray& out);
};

template <>
struct TypeSupport<msg::Log> {
  using Wire = ::rcl_interfaces::msg::dds_::Log_;
  using PubSubType = ::rcl_interfaces::msg::dds_::Log_PubSubType;
  static void to_wire(const msg::Log& in, Wire& out);
  static void from_wire(const Wire& in, msg::Log& out);
};

template <>
struct TypeSupport<msg::ParticipantEntitiesInfo> {
  using Wire = ::rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_;
  using PubSubType = ::rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_PubSubType;
  static void to_wire(const msg::ParticipantEntitiesInfo& in, Wire& out);
  static void from_wire(const Wire& in, msg::ParticipantEntitiesInfo& out);
};

template <>
struct TypeSupport<msg::Tube> {
  using Wire = ::vtt_msgs::msg::dds_::Tube_;
  using PubSubType = ::vtt_msgs::msg::dds_::Tube_PubSubType;
  static void to_wire(const msg::Tube& in, Wire& out);
  static void from_wire(const Wire& in, msg::Tube& out);
};

template <>
struct TypeSupport<msg::StateEnclosure> {
  using Wire = ::vtt_msgs::msg::dds_::StateEnclosure_;
  using PubSubType = ::vtt_msgs::msg::dds_::StateEnclosure_PubSubType;
  static void to_wire(const msg::StateEnclosure& in, Wire& out);
  static void from_wire(const Wire& in, msg::StateEnclosure& out);
};

template <>
struct TypeSupport<msg::Command> {
  using Wire = ::vtt_msgs::msg::dds_::Command_;
  using PubSubType = ::vtt_msgs::msg::dds_::Command_PubSubType;
  static void to_wire(const msg::Command& in, Wire& out);
  static void from_wire(const Wire& in, msg::Command& out);
};

template <>
struct TypeSupport<msg::StateStamped> {
  using Wire = ::vtt_msgs::msg::dds_::StateStamped_;
  using PubSubType = ::vtt_msgs::msg::dds_::StateStamped_PubSubType;
  static void to_wire(const msg::StateStamped& in, Wire& out);
  static void from_wire(const Wire& in, msg::StateStamped& out);
};

}  // namespace vtt::dds::fastdds
