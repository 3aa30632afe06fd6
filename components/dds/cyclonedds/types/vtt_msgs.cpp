// vtt_msgs: plain <-> idlc C structs.
#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds::detail {

void to_wire(const msg::Interval& in, vtt_msgs_msg_dds__Interval_& out) {
  out.lower = in.lower;
  out.upper = in.upper;
}
void from_wire(const vtt_msgs_msg_dds__Interval_& in, msg::Interval& out) {
  out.lower = in.lower;
  out.upper = in.upper;
}

void to_wire(const msg::StateBox& in, vtt_msgs_msg_dds__StateBox_& out) {
  to_wire(in.x, out.x);
  to_wire(in.y, out.y);
  to_wire(in.theta, out.theta);
}
void from_wire(const vtt_msgs_msg_dds__StateBox_& in, msg::StateBox& out) {
  from_wire(in.x, out.x);
  from_wire(in.y, out.y);
  from_wire(in.theta, out.theta);
}

void to_wire(const msg::PlanarBox& in, vtt_msgs_msg_dds__PlanarBox_& out) {
  to_wire(in.x, out.x);
  to_wire(in.y, out.y);
}
void from_wire(const vtt_msgs_msg_dds__PlanarBox_& in, msg::PlanarBox& out) {
  from_wire(in.x, out.x);
  from_wire(in.y, out.y);
}

void to_wire(const msg::FlatOutputBox& in, vtt_msgs_msg_dds__FlatOutputBox_& out) {
  to_wire(in.z1, out.z1);
  to_wire(in.z2, out.z2);
  to_wire(in.dz1, out.dz1);
  to_wire(in.dz2, out.dz2);
}
void from_wire(const vtt_msgs_msg_dds__FlatOutputBox_& in, msg::FlatOutputBox& out) {
  from_wire(in.z1, out.z1);
  from_wire(in.z2, out.z2);
  from_wire(in.dz1, out.dz1);
  from_wire(in.dz2, out.dz2);
}

void to_wire(const msg::TubeBox& in, vtt_msgs_msg_dds__TubeBox_& out) {
  to_wire(in.time, out.time);
  to_wire(in.state, out.state);
  to_wire(in.flat, out.flat);
}
void from_wire(const vtt_msgs_msg_dds__TubeBox_& in, msg::TubeBox& out) {
  from_wire(in.time, out.time);
  from_wire(in.state, out.state);
  from_wire(in.flat, out.flat);
}

void to_wire(const msg::Tube& in, vtt_msgs_msg_dds__Tube_& out) {
  to_wire(in.header, out.header);
  out.plan_id = in.plan_id;
  to_wire(in.workspace, out.workspace);
  to_wire("obstacles", in.obstacles, out.obstacles);
  to_wire(in.initial, out.initial);
  to_wire(in.goal, out.goal);
  to_wire("boxes", in.boxes, out.boxes);
}
void from_wire(const vtt_msgs_msg_dds__Tube_& in, msg::Tube& out) {
  from_wire(in.header, out.header);
  out.plan_id = in.plan_id;
  from_wire(in.workspace, out.workspace);
  from_wire(in.obstacles, out.obstacles);
  from_wire(in.initial, out.initial);
  from_wire(in.goal, out.goal);
  from_wire(in.boxes, out.boxes);
}

void to_wire(const msg::StateEnclosure& in, vtt_msgs_msg_dds__StateEnclosure_& out) {
  to_wire(in.header, out.header);
  out.seq = in.seq;
  to_wire(in.box, out.box);
}
void from_wire(const vtt_msgs_msg_dds__StateEnclosure_& in, msg::StateEnclosure& out) {
  from_wire(in.header, out.header);
  out.seq = in.seq;
  from_wire(in.box, out.box);
}

void to_wire(const msg::TimedStateBox& in, vtt_msgs_msg_dds__TimedStateBox_& out) {
  to_wire(in.time, out.time);
  to_wire(in.box, out.box);
}
void from_wire(const vtt_msgs_msg_dds__TimedStateBox_& in, msg::TimedStateBox& out) {
  from_wire(in.time, out.time);
  from_wire(in.box, out.box);
}

void to_wire(const msg::Command& in, vtt_msgs_msg_dds__Command_& out) {
  to_wire(in.header, out.header);
  out.seq = in.seq;
  out.plan_id = in.plan_id;
  out.v = in.v;
  out.u = in.u;
  to_wire(in.start, out.start);
  to_wire(in.horizon, out.horizon);
  out.target_box = in.target_box;
  to_wire("enclosure", in.enclosure, out.enclosure);
}
void from_wire(const vtt_msgs_msg_dds__Command_& in, msg::Command& out) {
  from_wire(in.header, out.header);
  out.seq = in.seq;
  out.plan_id = in.plan_id;
  out.v = in.v;
  out.u = in.u;
  from_wire(in.start, out.start);
  from_wire(in.horizon, out.horizon);
  out.target_box = in.target_box;
  from_wire(in.enclosure, out.enclosure);
}

void to_wire(const msg::StateStamped& in, vtt_msgs_msg_dds__StateStamped_& out) {
  to_wire(in.header, out.header);
  out.x = in.x;
  out.y = in.y;
  out.theta = in.theta;
}
void from_wire(const vtt_msgs_msg_dds__StateStamped_& in, msg::StateStamped& out) {
  from_wire(in.header, out.header);
  out.x = in.x;
  out.y = in.y;
  out.theta = in.theta;
}

}  // namespace vtt::dds::cyclonedds::detail
