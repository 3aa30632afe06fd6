// visualization_msgs: plain <-> idlc C structs.
#include "dds/cyclonedds/types/convert.hpp"

namespace vtt::dds::cyclonedds::detail {

void to_wire(const msg::UVCoordinate& in, visualization_msgs_msg_dds__UVCoordinate_& out) {
  out.u = in.u;
  out.v = in.v;
}
void from_wire(const visualization_msgs_msg_dds__UVCoordinate_& in, msg::UVCoordinate& out) {
  out.u = in.u;
  out.v = in.v;
}

void to_wire(const msg::MeshFile& in, visualization_msgs_msg_dds__MeshFile_& out) {
  out.filename = to_wire_string("filename", in.filename);
  to_wire("data", in.data, out.data);
}
void from_wire(const visualization_msgs_msg_dds__MeshFile_& in, msg::MeshFile& out) {
  out.filename = from_wire_string(in.filename);
  from_wire(in.data, out.data);
}

void to_wire(const msg::Marker& in, visualization_msgs_msg_dds__Marker_& out) {
  to_wire(in.header, out.header);
  out.ns = to_wire_string("ns", in.ns);
  out.id = in.id;
  out.type = in.type;
  out.action = in.action;
  to_wire(in.pose, out.pose);
  to_wire(in.scale, out.scale);
  to_wire(in.color, out.color);
  to_wire(in.lifetime, out.lifetime);
  out.frame_locked = in.frame_locked;
  to_wire("points", in.points, out.points);
  to_wire("colors", in.colors, out.colors);
  out.texture_resource = to_wire_string("texture_resource", in.texture_resource);
  to_wire(in.texture, out.texture);
  to_wire("uv_coordinates", in.uv_coordinates, out.uv_coordinates);
  out.text = to_wire_string("text", in.text);
  out.mesh_resource = to_wire_string("mesh_resource", in.mesh_resource);
  to_wire(in.mesh_file, out.mesh_file);
  out.mesh_use_embedded_materials = in.mesh_use_embedded_materials;
}
void from_wire(const visualization_msgs_msg_dds__Marker_& in, msg::Marker& out) {
  from_wire(in.header, out.header);
  out.ns = from_wire_string(in.ns);
  out.id = in.id;
  out.type = in.type;
  out.action = in.action;
  from_wire(in.pose, out.pose);
  from_wire(in.scale, out.scale);
  from_wire(in.color, out.color);
  from_wire(in.lifetime, out.lifetime);
  out.frame_locked = in.frame_locked;
  from_wire(in.points, out.points);
  from_wire(in.colors, out.colors);
  out.texture_resource = from_wire_string(in.texture_resource);
  from_wire(in.texture, out.texture);
  from_wire(in.uv_coordinates, out.uv_coordinates);
  out.text = from_wire_string(in.text);
  out.mesh_resource = from_wire_string(in.mesh_resource);
  from_wire(in.mesh_file, out.mesh_file);
  out.mesh_use_embedded_materials = in.mesh_use_embedded_materials;
}

void to_wire(const msg::MarkerArray& in, visualization_msgs_msg_dds__MarkerArray_& out) {
  to_wire("markers", in.markers, out.markers);
}
void from_wire(const visualization_msgs_msg_dds__MarkerArray_& in, msg::MarkerArray& out) {
  from_wire(in.markers, out.markers);
}

}  // namespace vtt::dds::cyclonedds::detail
