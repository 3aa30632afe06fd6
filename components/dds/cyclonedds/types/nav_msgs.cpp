// nav_msgs: plain <-> idlc C structs.
#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds::detail {

void to_wire(const msg::Path& in, nav_msgs_msg_dds__Path_& out) {
  to_wire(in.header, out.header);
  to_wire("poses", in.poses, out.poses);
}
void from_wire(const nav_msgs_msg_dds__Path_& in, msg::Path& out) {
  from_wire(in.header, out.header);
  from_wire(in.poses, out.poses);
}

}  // namespace vtt::dds::cyclonedds::detail
