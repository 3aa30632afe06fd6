#pragma once
/// Every top-level message type vtt puts on the wire: each vendor's type support (its
/// serialize/deserialize) and the transport (dds/transport/message_types.hpp) instantiate their
/// templates from this one list.
#include "dds/messages/traits.hpp"

// X(type) for each top-level message type.
#define VTT_DDS_FOR_EACH_MESSAGE_TYPE(X) \
  X(::vtt::msg::PoseStamped)             \
  X(::vtt::msg::Twist)                   \
  X(::vtt::msg::TwistStamped)            \
  X(::vtt::msg::Path)                    \
  X(::vtt::msg::MarkerArray)             \
  X(::vtt::msg::DiagnosticArray)         \
  X(::vtt::msg::Log)                     \
  X(::vtt::msg::ParticipantEntitiesInfo) \
  X(::vtt::msg::Tube)                    \
  X(::vtt::msg::StateEnclosure)          \
  X(::vtt::msg::Command)                 \
  X(::vtt::msg::StateStamped)
