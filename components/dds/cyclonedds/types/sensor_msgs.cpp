// sensor_msgs: plain <-> idlc C structs.
#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds::detail {

void to_wire(const msg::CompressedImage& in, sensor_msgs_msg_dds__CompressedImage_& out) {
  to_wire(in.header, out.header);
  out.format = to_wire_string("format", in.format);
  to_wire("data", in.data, out.data);
}
void from_wire(const sensor_msgs_msg_dds__CompressedImage_& in, msg::CompressedImage& out) {
  from_wire(in.header, out.header);
  out.format = from_wire_string(in.format);
  from_wire(in.data, out.data);
}

}  // namespace vtt::dds::cyclonedds::detail
