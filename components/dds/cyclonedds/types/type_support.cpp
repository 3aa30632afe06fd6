// TypeSupport<T> members: descriptors and exception-safe wrappers of the overloads in
// convert.hpp.
#include "dds/cyclonedds/types/type_support.hpp"

#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds {
namespace {

/// On exception the partly filled sample is released, so `out` owns nothing.
template <class Plain, class Wire>
void to_wire_or_nothing(const Plain& in, Wire& out, const dds_topic_descriptor_t* descriptor) {
  out = Wire{};
  try {
    detail::to_wire(in, out);
  } catch (...) {
    dds_sample_free(&out, descriptor, DDS_FREE_CONTENTS);
    out = Wire{};
    throw;
  }
}

}  // namespace

// The idlc descriptor already carries "geometry_msgs::msg::dds_::PoseStamped_" (checked by a unit
// test).
const dds_topic_descriptor_t* TypeSupport<msg::PoseStamped>::descriptor() {
  return &geometry_msgs_msg_dds__PoseStamped__desc;
}
void TypeSupport<msg::PoseStamped>::to_wire(const msg::PoseStamped& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::PoseStamped>::from_wire(const Wire& in, msg::PoseStamped& out) {
  detail::from_wire(in, out);
}

// The idlc descriptor already carries "geometry_msgs::msg::dds_::Twist_" (checked by a unit test).
const dds_topic_descriptor_t* TypeSupport<msg::Twist>::descriptor() {
  return &geometry_msgs_msg_dds__Twist__desc;
}
void TypeSupport<msg::Twist>::to_wire(const msg::Twist& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::Twist>::from_wire(const Wire& in, msg::Twist& out) {
  detail::from_wire(in, out);
}

// The idlc descriptor already carries "geometry_msgs::msg::dds_::TwistStamped_" (checked by a unit
// test).
const dds_topic_descriptor_t* TypeSupport<msg::TwistStamped>::descriptor() {
  return &geometry_msgs_msg_dds__TwistStamped__desc;
}
void TypeSupport<msg::TwistStamped>::to_wire(const msg::TwistStamped& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::TwistStamped>::from_wire(const Wire& in, msg::TwistStamped& out) {
  detail::from_wire(in, out);
}

// The idlc descriptor already carries "nav_msgs::msg::dds_::Path_" (checked by a unit test).
const dds_topic_descriptor_t* TypeSupport<msg::Path>::descriptor() {
  return &nav_msgs_msg_dds__Path__desc;
}
void TypeSupport<msg::Path>::to_wire(const msg::Path& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::Path>::from_wire(const Wire& in, msg::Path& out) {
  detail::from_wire(in, out);
}

// The idlc descriptor already carries "visualization_msgs::msg::dds_::MarkerArray_" (checked by a
// unit test).
const dds_topic_descriptor_t* TypeSupport<msg::MarkerArray>::descriptor() {
  return &visualization_msgs_msg_dds__MarkerArray__desc;
}
void TypeSupport<msg::MarkerArray>::to_wire(const msg::MarkerArray& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::MarkerArray>::from_wire(const Wire& in, msg::MarkerArray& out) {
  detail::from_wire(in, out);
}

// The idlc descriptor already carries "diagnostic_msgs::msg::dds_::DiagnosticArray_" (checked by a
// unit test).
const dds_topic_descriptor_t* TypeSupport<msg::DiagnosticArray>::descriptor() {
  return &diagnostic_msgs_msg_dds__DiagnosticArray__desc;
}
void TypeSupport<msg::DiagnosticArray>::to_wire(const msg::DiagnosticArray& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::DiagnosticArray>::from_wire(const Wire& in, msg::DiagnosticArray& out) {
  detail::from_wire(in, out);
}

// The idlc descriptor already carries "rcl_interfaces::msg::dds_::Log_" (checked by a unit test).
const dds_topic_descriptor_t* TypeSupport<msg::Log>::descriptor() {
  return &rcl_interfaces_msg_dds__Log__desc;
}
void TypeSupport<msg::Log>::to_wire(const msg::Log& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::Log>::from_wire(const Wire& in, msg::Log& out) { detail::from_wire(in, out); }

// The idlc descriptor already carries "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_"
// (checked by a unit test).
const dds_topic_descriptor_t* TypeSupport<msg::ParticipantEntitiesInfo>::descriptor() {
  return &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc;
}
void TypeSupport<msg::ParticipantEntitiesInfo>::to_wire(const msg::ParticipantEntitiesInfo& in,
                                                        Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::ParticipantEntitiesInfo>::from_wire(const Wire& in,
                                                          msg::ParticipantEntitiesInfo& out) {
  detail::from_wire(in, out);
}

// The idlc descriptor already carries "vtt_msgs::msg::dds_::Tube_" (checked by a unit test).
const dds_topic_descriptor_t* TypeSupport<msg::Tube>::descriptor() {
  return &vtt_msgs_msg_dds__Tube__desc;
}
void TypeSupport<msg::Tube>::to_wire(const msg::Tube& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::Tube>::from_wire(const Wire& in, msg::Tube& out) {
  detail::from_wire(in, out);
}

// The idlc descriptor already carries "vtt_msgs::msg::dds_::StateEnclosure_" (checked by a unit
// test).
const dds_topic_descriptor_t* TypeSupport<msg::StateEnclosure>::descriptor() {
  return &vtt_msgs_msg_dds__StateEnclosure__desc;
}
void TypeSupport<msg::StateEnclosure>::to_wire(const msg::StateEnclosure& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::StateEnclosure>::from_wire(const Wire& in, msg::StateEnclosure& out) {
  detail::from_wire(in, out);
}

// The idlc descriptor already carries "vtt_msgs::msg::dds_::Command_" (checked by a unit test).
const dds_topic_descriptor_t* TypeSupport<msg::Command>::descriptor() {
  return &vtt_msgs_msg_dds__Command__desc;
}
void TypeSupport<msg::Command>::to_wire(const msg::Command& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::Command>::from_wire(const Wire& in, msg::Command& out) {
  detail::from_wire(in, out);
}

// The idlc descriptor already carries "vtt_msgs::msg::dds_::StateStamped_" (checked by a unit
// test).
const dds_topic_descriptor_t* TypeSupport<msg::StateStamped>::descriptor() {
  return &vtt_msgs_msg_dds__StateStamped__desc;
}
void TypeSupport<msg::StateStamped>::to_wire(const msg::StateStamped& in, Wire& out) {
  to_wire_or_nothing(in, out, descriptor());
}
void TypeSupport<msg::StateStamped>::from_wire(const Wire& in, msg::StateStamped& out) {
  detail::from_wire(in, out);
}

}  // namespace vtt::dds::cyclonedds
