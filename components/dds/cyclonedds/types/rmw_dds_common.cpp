// rmw_dds_common: plain <-> idlc C structs.
#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds::detail {

void to_wire(const msg::Gid& in, rmw_dds_common_msg_dds__Gid_& out) {
  std::memcpy(out.data, in.data.data(), sizeof out.data);
}
void from_wire(const rmw_dds_common_msg_dds__Gid_& in, msg::Gid& out) {
  std::memcpy(out.data.data(), in.data, sizeof in.data);
}

void to_wire(const msg::NodeEntitiesInfo& in, rmw_dds_common_msg_dds__NodeEntitiesInfo_& out) {
  to_wire_bounded("node_namespace", in.node_namespace, out.node_namespace);
  to_wire_bounded("node_name", in.node_name, out.node_name);
  to_wire("reader_gid_seq", in.reader_gid_seq, out.reader_gid_seq);
  to_wire("writer_gid_seq", in.writer_gid_seq, out.writer_gid_seq);
}
void from_wire(const rmw_dds_common_msg_dds__NodeEntitiesInfo_& in, msg::NodeEntitiesInfo& out) {
  out.node_namespace = from_wire_string(in.node_namespace);
  out.node_name = from_wire_string(in.node_name);
  from_wire(in.reader_gid_seq, out.reader_gid_seq);
  from_wire(in.writer_gid_seq, out.writer_gid_seq);
}

void to_wire(const msg::ParticipantEntitiesInfo& in,
             rmw_dds_common_msg_dds__ParticipantEntitiesInfo_& out) {
  to_wire(in.gid, out.gid);
  to_wire("node_entities_info_seq", in.node_entities_info_seq, out.node_entities_info_seq);
}
void from_wire(const rmw_dds_common_msg_dds__ParticipantEntitiesInfo_& in,
               msg::ParticipantEntitiesInfo& out) {
  from_wire(in.gid, out.gid);
  from_wire(in.node_entities_info_seq, out.node_entities_info_seq);
}

}  // namespace vtt::dds::cyclonedds::detail
