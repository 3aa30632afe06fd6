// rmw_dds_common: plain <-> Fast DDS generated classes.
#include "dds/fastdds/types/convert.hpp"

namespace vtt::dds::fastdds::detail {

using namespace rmw_dds_common::msg::dds_;  // the generated wire types

namespace {
// string<256> in rmw_dds_common/msg/NodeEntitiesInfo.msg; fixed_string would truncate silently.
constexpr std::size_t kNodeNameBound = 256;
}  // namespace

void to_wire(const msg::Gid& in, Gid_& out) { out.data(in.data); }
void from_wire(const Gid_& in, msg::Gid& out) { out.data = in.data(); }

void to_wire(const msg::NodeEntitiesInfo& in, NodeEntitiesInfo_& out) {
  msg::check_wire_string("node_namespace", in.node_namespace, kNodeNameBound);
  msg::check_wire_string("node_name", in.node_name, kNodeNameBound);
  out.node_namespace(in.node_namespace);
  out.node_name(in.node_name);
  to_wire(in.reader_gid_seq, out.reader_gid_seq());
  to_wire(in.writer_gid_seq, out.writer_gid_seq());
}
void from_wire(const NodeEntitiesInfo_& in, msg::NodeEntitiesInfo& out) {
  out.node_namespace = in.node_namespace().to_string();
  out.node_name = in.node_name().to_string();
  from_wire(in.reader_gid_seq(), out.reader_gid_seq);
  from_wire(in.writer_gid_seq(), out.writer_gid_seq);
}

void to_wire(const msg::ParticipantEntitiesInfo& in, ParticipantEntitiesInfo_& out) {
  to_wire(in.gid, out.gid());
  to_wire(in.node_entities_info_seq, out.node_entities_info_seq());
}
void from_wire(const ParticipantEntitiesInfo_& in, msg::ParticipantEntitiesInfo& out) {
  from_wire(in.gid(), out.gid);
  from_wire(in.node_entities_info_seq(), out.node_entities_info_seq);
}

}  // namespace vtt::dds::fastdds::detail
