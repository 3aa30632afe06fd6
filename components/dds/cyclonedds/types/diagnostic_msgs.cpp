// diagnostic_msgs: plain <-> idlc C structs.
#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds::detail {

void to_wire(const msg::KeyValue& in, diagnostic_msgs_msg_dds__KeyValue_& out) {
  out.key = to_wire_string("key", in.key);
  out.value = to_wire_string("value", in.value);
}
void from_wire(const diagnostic_msgs_msg_dds__KeyValue_& in, msg::KeyValue& out) {
  out.key = from_wire_string(in.key);
  out.value = from_wire_string(in.value);
}

void to_wire(const msg::DiagnosticStatus& in, diagnostic_msgs_msg_dds__DiagnosticStatus_& out) {
  out.level = in.level;
  out.name = to_wire_string("name", in.name);
  out.message = to_wire_string("message", in.message);
  out.hardware_id = to_wire_string("hardware_id", in.hardware_id);
  to_wire("values", in.values, out.values);
}
void from_wire(const diagnostic_msgs_msg_dds__DiagnosticStatus_& in, msg::DiagnosticStatus& out) {
  out.level = in.level;
  out.name = from_wire_string(in.name);
  out.message = from_wire_string(in.message);
  out.hardware_id = from_wire_string(in.hardware_id);
  from_wire(in.values, out.values);
}

void to_wire(const msg::DiagnosticArray& in, diagnostic_msgs_msg_dds__DiagnosticArray_& out) {
  to_wire(in.header, out.header);
  to_wire("status", in.status, out.status);
}
void from_wire(const diagnostic_msgs_msg_dds__DiagnosticArray_& in, msg::DiagnosticArray& out) {
  from_wire(in.header, out.header);
  from_wire(in.status, out.status);
}

}  // namespace vtt::dds::cyclonedds::detail
