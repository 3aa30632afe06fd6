// builtin_interfaces: plain <-> Fast DDS generated classes.
#include "dds/fastdds/types/convert.hpp"

namespace vtt::dds::fastdds::detail {

void to_wire(const msg::Time& in, builtin_interfaces::msg::dds_::Time_& out) {
  out.sec(in.sec);
  out.nanosec(in.nanosec);
}
void from_wire(const builtin_interfaces::msg::dds_::Time_& in, msg::Time& out) {
  out.sec = in.sec();
  out.nanosec = in.nanosec();
}

void to_wire(const msg::Duration& in, builtin_interfaces::msg::dds_::Duration_& out) {
  out.sec(in.sec);
  out.nanosec(in.nanosec);
}
void from_wire(const builtin_interfaces::msg::dds_::Duration_& in, msg::Duration& out) {
  out.sec = in.sec();
  out.nanosec = in.nanosec();
}

}  // namespace vtt::dds::fastdds::detail
