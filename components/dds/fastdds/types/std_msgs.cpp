// std_msgs: plain <-> Fast DDS generated classes.
#include "dds/fastdds/types/convert.hpp"

namespace vtt::dds::fastdds::detail {

void to_wire(const msg::Header& in, std_msgs::msg::dds_::Header_& out) {
  to_wire(in.stamp, out.stamp());
  msg::check_wire_string("header.frame_id", in.frame_id);
  out.frame_id(in.frame_id);
}
void from_wire(const std_msgs::msg::dds_::Header_& in, msg::Header& out) {
  from_wire(in.stamp(), out.stamp);
  out.frame_id = in.frame_id();
}

void to_wire(const msg::ColorRGBA& in, std_msgs::msg::dds_::ColorRGBA_& out) {
  out.r(in.r);
  out.g(in.g);
  out.b(in.b);
  out.a(in.a);
}
void from_wire(const std_msgs::msg::dds_::ColorRGBA_& in, msg::ColorRGBA& out) {
  out.r = in.r();
  out.g = in.g();
  out.b = in.b();
  out.a = in.a();
}

}  // namespace vtt::dds::fastdds::detail
