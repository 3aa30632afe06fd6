// rcl_interfaces: plain <-> idlc C structs.
#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds::detail {

void to_wire(const msg::Log& in, rcl_interfaces_msg_dds__Log_& out) {
  to_wire(in.stamp, out.stamp);
  out.level = in.level;
  out.name = to_wire_string("name", in.name);
  out.msg = to_wire_string("msg", in.msg);
  out.file = to_wire_string("file", in.file);
  out.function = to_wire_string("function", in.function);
  out.line = in.line;
}
void from_wire(const rcl_interfaces_msg_dds__Log_& in, msg::Log& out) {
  from_wire(in.stamp, out.stamp);
  out.level = in.level;
  out.name = from_wire_string(in.name);
  out.msg = from_wire_string(in.msg);
  out.file = from_wire_string(in.file);
  out.function = from_wire_string(in.function);
  out.line = in.line;
}

}  // namespace vtt::dds::cyclonedds::detail
