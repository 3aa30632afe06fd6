#pragma once
/// Names of every message type on the wire, and edge validation of incoming samples.
#include <optional>
#include <string>
#include <string_view>

#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::msg {

/// MessageTraits<T>::kRosName is "pkg/msg/Type" (what ROS 2 tools print);
/// MessageTraits<T>::kDdsName is "pkg::msg::dds_::Type_" (the DDS type name on the wire).
template <class T>
struct MessageTraits;

#define VTT_MESSAGE_TRAITS(Type, pkg)                                            \
  template <>                                                                    \
  struct MessageTraits<Type> {                                                   \
    static constexpr std::string_view kRosName = #pkg "/msg/" #Type;             \
    static constexpr std::string_view kDdsName = #pkg "::msg::dds_::" #Type "_"; \
  }

VTT_MESSAGE_TRAITS(PoseStamped, geometry_msgs);
VTT_MESSAGE_TRAITS(Twist, geometry_msgs);
VTT_MESSAGE_TRAITS(TwistStamped, geometry_msgs);
VTT_MESSAGE_TRAITS(Path, nav_msgs);
VTT_MESSAGE_TRAITS(MarkerArray, visualization_msgs);
VTT_MESSAGE_TRAITS(DiagnosticArray, diagnostic_msgs);
VTT_MESSAGE_TRAITS(Log, rcl_interfaces);
VTT_MESSAGE_TRAITS(ParticipantEntitiesInfo, rmw_dds_common);
VTT_MESSAGE_TRAITS(Tube, vtt_msgs);
VTT_MESSAGE_TRAITS(StateEnclosure, vtt_msgs);
VTT_MESSAGE_TRAITS(Command, vtt_msgs);
VTT_MESSAGE_TRAITS(StateStamped, vtt_msgs);
#undef VTT_MESSAGE_TRAITS

/// Edge validation: returns why a received sample must not reach the method (NaN or infinite
/// numbers, inverted intervals, absurd sizes), or nothing when it is well formed. The message
/// names the field and the offending value, e.g. "boxes[12].state.x: lower 3 > upper 2".
/// Types without semantic constraints (markers, diagnostics) always pass.
std::optional<std::string> validate(const Tube& m);
std::optional<std::string> validate(const StateEnclosure& m);
std::optional<std::string> validate(const Command& m);
std::optional<std::string> validate(const StateStamped& m);
/// A log record: its level is one of the five of rcl_interfaces/msg/Log, no text holds a NUL.
std::optional<std::string> validate(const Log& m);
template <class T>
std::optional<std::string> validate(const T&) {
  return std::nullopt;
}

}  // namespace vtt::msg
