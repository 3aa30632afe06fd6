// builtin_interfaces: plain <-> idlc C structs.
#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds::detail {

void to_wire(const msg::Time& in, builtin_interfaces_msg_dds__Time_& out) {
  out.sec = in.sec;
  out.nanosec = in.nanosec;
}
void from_wire(const builtin_interfaces_msg_dds__Time_& in, msg::Time& out) {
  out.sec = in.sec;
  out.nanosec = in.nanosec;
}

void to_wire(const msg::Duration& in, builtin_interfaces_msg_dds__Duration_& out) {
  out.sec = in.sec;
  out.nanosec = in.nanosec;
}
void from_wire(const builtin_interfaces_msg_dds__Duration_& in, msg::Duration& out) {
  out.sec = in.sec;
  out.nanosec = in.nanosec;
}

}  // namespace vtt::dds::cyclonedds::detail
