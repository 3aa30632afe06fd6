// TypeSupport<T> members: the public face of the overloads in convert.hpp.
#include "dds/fastdds/types/type_support.hpp"

#include "dds/fastdds/types/convert.hpp"

namespace vtt::dds::fastdds {

void TypeSupport<msg::PoseStamped>::to_wire(const msg::PoseStamped& in, Wire& out) {
  detail::to_wire(in, out);
}
void TypeSupport<msg::PoseStamped>::from_wire(const Wire& in, msg::PoseStamped& out) {
  detail::from_wire(in, out);
}

void TypeSupport<msg::Twist>::to_wire(const msg::Twist& in, Wire& out) { detail::to_wire(in, out); }
void TypeSupport<msg::Twist>::from_wire(const Wire& in, msg::Twist& out) {
  detail::from_wire(in, out);
}

void TypeSupport<msg::TwistStamped>::to_wire(const msg::TwistStamped& in, Wire& out) {
  detail::to_wire(in, out);
}
void TypeSupport<msg::TwistStamped>::from_wire(const Wire& in, msg::TwistStamped& out) {
  detail::from_wire(in, out);
}

void TypeSupport<msg::Path>::to_wire(const msg::Path& in, Wire& out) { detail::to_wire(in, out); }
void TypeSupport<msg::Path>::from_wire(const Wire& in, msg::Path& out) {
  detail::from_wire(in, out);
}

void TypeSupport<msg::MarkerArray>::to_wire(const msg::MarkerArray& in, Wire& out) {
  detail::to_wire(in, out);
}
void TypeSupport<msg::MarkerArray>::from_wire(const Wire& in, msg::MarkerArray& out) {
  detail::from_wire(in, out);
}

void TypeSupport<msg::DiagnosticArray>::to_wire(const msg::DiagnosticArray& in, Wire& out) {
  detail::to_wire(in, out);
}
void TypeSupport<msg::DiagnosticArray>::from_wire(const Wire& in, msg::DiagnosticArray& out) {
  detail::from_wire(in, out);
}

void TypeSupport<msg::Log>::to_wire(const msg::Log& in, Wire& out) { detail::to_wire(in, out); }
void TypeSupport<msg::Log>::from_wire(const Wire& in, msg::Log& out) { detail::from_wire(in, out); }

void TypeSupport<msg::ParticipantEntitiesInfo>::to_wire(const msg::ParticipantEntitiesInfo& in,
                                                        Wire& out) {
  detail::to_wire(in, out);
}
void TypeSupport<msg::ParticipantEntitiesInfo>::from_wire(const Wire& in,
                                                          msg::ParticipantEntitiesInfo& out) {
  detail::from_wire(in, out);
}

void TypeSupport<msg::Tube>::to_wire(const msg::Tube& in, Wire& out) { detail::to_wire(in, out); }
void TypeSupport<msg::Tube>::from_wire(const Wire& in, msg::Tube& out) {
  detail::from_wire(in, out);
}

void TypeSupport<msg::StateEnclosure>::to_wire(const msg::StateEnclosure& in, Wire& out) {
  detail::to_wire(in, out);
}
void TypeSupport<msg::StateEnclosure>::from_wire(const Wire& in, msg::StateEnclosure& out) {
  detail::from_wire(in, out);
}

void TypeSupport<msg::Command>::to_wire(const msg::Command& in, Wire& out) {
  detail::to_wire(in, out);
}
void TypeSupport<msg::Command>::from_wire(const Wire& in, msg::Command& out) {
  detail::from_wire(in, out);
}

void TypeSupport<msg::StateStamped>::to_wire(const msg::StateStamped& in, Wire& out) {
  detail::to_wire(in, out);
}
void TypeSupport<msg::StateStamped>::from_wire(const Wire& in, msg::StateStamped& out) {
  detail::from_wire(in, out);
}

}  // namespace vtt::dds::fastdds
