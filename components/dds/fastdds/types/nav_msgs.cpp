// nav_msgs: plain <-> Fast DDS generated classes.
#include "dds/fastdds/types/convert.hpp"

namespace vtt::dds::fastdds::detail {

void to_wire(const msg::Path& in, nav_msgs::msg::dds_::Path_& out) {
  to_wire(in.header, out.header());
  to_wire(in.poses, out.poses());
}
void from_wire(const nav_msgs::msg::dds_::Path_& in, msg::Path& out) {
  from_wire(in.header(), out.header);
  from_wire(in.poses(), out.poses);
}

}  // namespace vtt::dds::fastdds::detail
