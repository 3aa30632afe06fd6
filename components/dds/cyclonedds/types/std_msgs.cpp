// std_msgs: plain <-> idlc C structs.
#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds::detail {

void to_wire(const msg::Header& in, std_msgs_msg_dds__Header_& out) {
  to_wire(in.stamp, out.stamp);
  out.frame_id = to_wire_string("frame_id", in.frame_id);
}
void from_wire(const std_msgs_msg_dds__Header_& in, msg::Header& out) {
  from_wire(in.stamp, out.stamp);
  out.frame_id = from_wire_string(in.frame_id);
}

void to_wire(const msg::ColorRGBA& in, std_msgs_msg_dds__ColorRGBA_& out) {
  out.r = in.r;
  out.g = in.g;
  out.b = in.b;
  out.a = in.a;
}
void from_wire(const std_msgs_msg_dds__ColorRGBA_& in, msg::ColorRGBA& out) {
  out.r = in.r;
  out.g = in.g;
  out.b = in.b;
  out.a = in.a;
}

}  // namespace vtt::dds::cyclonedds::detail
