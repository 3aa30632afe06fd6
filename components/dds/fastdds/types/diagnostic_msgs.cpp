// diagnostic_msgs: plain <-> Fast DDS generated classes.
#include "dds/fastdds/types/convert.hpp"

namespace vtt::dds::fastdds::detail {

using namespace diagnostic_msgs::msg::dds_;  // the generated wire types

void to_wire(const msg::KeyValue& in, KeyValue_& out) {
  msg::check_wire_string("values[].key", in.key);
  msg::check_wire_string("values[].value", in.value);
  out.key(in.key);
  out.value(in.value);
}
void from_wire(const KeyValue_& in, msg::KeyValue& out) {
  out.key = in.key();
  out.value = in.value();
}

void to_wire(const msg::DiagnosticStatus& in, DiagnosticStatus_& out) {
  out.level(in.level);
  msg::check_wire_string("status[].name", in.name);
  msg::check_wire_string("status[].message", in.message);
  msg::check_wire_string("status[].hardware_id", in.hardware_id);
  out.name(in.name);
  out.message(in.message);
  out.hardware_id(in.hardware_id);
  to_wire(in.values, out.values());
}
void from_wire(const DiagnosticStatus_& in, msg::DiagnosticStatus& out) {
  out.level = in.level();
  out.name = in.name();
  out.message = in.message();
  out.hardware_id = in.hardware_id();
  from_wire(in.values(), out.values);
}

void to_wire(const msg::DiagnosticArray& in, DiagnosticArray_& out) {
  to_wire(in.header, out.header());
  to_wire(in.status, out.status());
}
void from_wire(const DiagnosticArray_& in, msg::DiagnosticArray& out) {
  from_wire(in.header(), out.header);
  from_wire(in.status(), out.status);
}

}  // namespace vtt::dds::fastdds::detail
