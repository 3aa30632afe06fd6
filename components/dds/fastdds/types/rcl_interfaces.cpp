// rcl_interfaces: plain <-> Fast DDS generated classes.
#include "dds/fastdds/types/convert.hpp"

namespace vtt::dds::fastdds::detail {

using namespace rcl_interfaces::msg::dds_;  // the generated wire types

void to_wire(const msg::Log& in, Log_& out) {
  to_wire(in.stamp, out.stamp());
  out.level(in.level);
  msg::check_wire_string("name", in.name);
  msg::check_wire_string("msg", in.msg);
  msg::check_wire_string("file", in.file);
  msg::check_wire_string("function", in.function);
  out.name(in.name);
  out.msg(in.msg);
  out.file(in.file);
  out.function(in.function);
  out.line(in.line);
}
void from_wire(const Log_& in, msg::Log& out) {
  from_wire(in.stamp(), out.stamp);
  out.level = in.level();
  out.name = in.name();
  out.msg = in.msg();
  out.file = in.file();
  out.function = in.function();
  out.line = in.line();
}

}  // namespace vtt::dds::fastdds::detail
