// geometry_msgs: plain <-> idlc C structs.
#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds::detail {

void to_wire(const msg::Point& in, geometry_msgs_msg_dds__Point_& out) {
  out.x = in.x;
  out.y = in.y;
  out.z = in.z;
}
void from_wire(const geometry_msgs_msg_dds__Point_& in, msg::Point& out) {
  out.x = in.x;
  out.y = in.y;
  out.z = in.z;
}

void to_wire(const msg::Vector3& in, geometry_msgs_msg_dds__Vector3_& out) {
  out.x = in.x;
  out.y = in.y;
  out.z = in.z;
}
void from_wire(const geometry_msgs_msg_dds__Vector3_& in, msg::Vector3& out) {
  out.x = in.x;
  out.y = in.y;
  out.z = in.z;
}

void to_wire(const msg::Quaternion& in, geometry_msgs_msg_dds__Quaternion_& out) {
  out.x = in.x;
  out.y = in.y;
  out.z = in.z;
  out.w = in.w;
}
void from_wire(const geometry_msgs_msg_dds__Quaternion_& in, msg::Quaternion& out) {
  out.x = in.x;
  out.y = in.y;
  out.z = in.z;
  out.w = in.w;
}

void to_wire(const msg::Pose& in, geometry_msgs_msg_dds__Pose_& out) {
  to_wire(in.position, out.position);
  to_wire(in.orientation, out.orientation);
}
void from_wire(const geometry_msgs_msg_dds__Pose_& in, msg::Pose& out) {
  from_wire(in.position, out.position);
  from_wire(in.orientation, out.orientation);
}

void to_wire(const msg::PoseStamped& in, geometry_msgs_msg_dds__PoseStamped_& out) {
  to_wire(in.header, out.header);
  to_wire(in.pose, out.pose);
}
void from_wire(const geometry_msgs_msg_dds__PoseStamped_& in, msg::PoseStamped& out) {
  from_wire(in.header, out.header);
  from_wire(in.pose, out.pose);
}

void to_wire(const msg::Twist& in, geometry_msgs_msg_dds__Twist_& out) {
  to_wire(in.linear, out.linear);
  to_wire(in.angular, out.angular);
}
void from_wire(const geometry_msgs_msg_dds__Twist_& in, msg::Twist& out) {
  from_wire(in.linear, out.linear);
  from_wire(in.angular, out.angular);
}

void to_wire(const msg::TwistStamped& in, geometry_msgs_msg_dds__TwistStamped_& out) {
  to_wire(in.header, out.header);
  to_wire(in.twist, out.twist);
}
void from_wire(const geometry_msgs_msg_dds__TwistStamped_& in, msg::TwistStamped& out) {
  from_wire(in.header, out.header);
  from_wire(in.twist, out.twist);
}

}  // namespace vtt::dds::cyclonedds::detail
