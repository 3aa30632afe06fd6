// sensor_msgs: plain <-> Fast DDS generated classes.
#include "dds/fastdds/types/convert.hpp"

namespace vtt::dds::fastdds::detail {

void to_wire(const msg::CompressedImage& in, sensor_msgs::msg::dds_::CompressedImage_& out) {
  to_wire(in.header, out.header());
  msg::check_wire_string("format", in.format);
  out.format(in.format);
  out.data(in.data);
}
void from_wire(const sensor_msgs::msg::dds_::CompressedImage_& in, msg::CompressedImage& out) {
  from_wire(in.header(), out.header);
  out.format = in.format();
  out.data = in.data();
}

}  // namespace vtt::dds::fastdds::detail
