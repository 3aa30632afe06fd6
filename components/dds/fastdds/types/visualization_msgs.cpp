// visualization_msgs: plain <-> Fast DDS generated classes.
#include "dds/fastdds/types/convert.hpp"

namespace vtt::dds::fastdds::detail {

using namespace visualization_msgs::msg::dds_;  // the generated wire types

void to_wire(const msg::UVCoordinate& in, UVCoordinate_& out) {
  out.u(in.u);
  out.v(in.v);
}
void from_wire(const UVCoordinate_& in, msg::UVCoordinate& out) {
  out.u = in.u();
  out.v = in.v();
}

void to_wire(const msg::MeshFile& in, MeshFile_& out) {
  msg::check_wire_string("mesh_file.filename", in.filename);
  out.filename(in.filename);
  out.data(in.data);
}
void from_wire(const MeshFile_& in, msg::MeshFile& out) {
  out.filename = in.filename();
  out.data = in.data();
}

void to_wire(const msg::Marker& in, Marker_& out) {
  to_wire(in.header, out.header());
  msg::check_wire_string("ns", in.ns);
  out.ns(in.ns);
  out.id(in.id);
  out.type(in.type);
  out.action(in.action);
  to_wire(in.pose, out.pose());
  to_wire(in.scale, out.scale());
  to_wire(in.color, out.color());
  to_wire(in.lifetime, out.lifetime());
  out.frame_locked(in.frame_locked);
  to_wire(in.points, out.points());
  to_wire(in.colors, out.colors());
  msg::check_wire_string("texture_resource", in.texture_resource);
  out.texture_resource(in.texture_resource);
  to_wire(in.texture, out.texture());
  to_wire(in.uv_coordinates, out.uv_coordinates());
  msg::check_wire_string("text", in.text);
  out.text(in.text);
  msg::check_wire_string("mesh_resource", in.mesh_resource);
  out.mesh_resource(in.mesh_resource);
  to_wire(in.mesh_file, out.mesh_file());
  out.mesh_use_embedded_materials(in.mesh_use_embedded_materials);
}
void from_wire(const Marker_& in, msg::Marker& out) {
  from_wire(in.header(), out.header);
  out.ns = in.ns();
  out.id = in.id();
  out.type = in.type();
  out.action = in.action();
  from_wire(in.pose(), out.pose);
  from_wire(in.scale(), out.scale);
  from_wire(in.color(), out.color);
  from_wire(in.lifetime(), out.lifetime);
  out.frame_locked = in.frame_locked();
  from_wire(in.points(), out.points);
  from_wire(in.colors(), out.colors);
  out.texture_resource = in.texture_resource();
  from_wire(in.texture(), out.texture);
  from_wire(in.uv_coordinates(), out.uv_coordinates);
  out.text = in.text();
  out.mesh_resource = in.mesh_resource();
  from_wire(in.mesh_file(), out.mesh_file);
  out.mesh_use_embedded_materials = in.mesh_use_embedded_materials();
}

void to_wire(const msg::MarkerArray& in, MarkerArray_& out) { to_wire(in.markers, out.markers()); }
void from_wire(const MarkerArray_& in, msg::MarkerArray& out) {
  from_wire(in.markers(), out.markers);
}

}  // namespace vtt::dds::fastdds::detail
