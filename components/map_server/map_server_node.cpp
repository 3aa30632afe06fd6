#include "map_server/map_server_node.hpp"

#include <chrono>
#include <ostream>
#include <thread>

#include "config/parameter_table.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "node/map_message.hpp"
#include "node/wire_time.hpp"
#include "ros2/graph/node_graph.hpp"

namespace vtt::map_server_node {

namespace {

using S = MapServerSettings;
using Table = config::ParameterTable<S>;

const Table& table() {
  static const Table kTable(
      "/map_server",
      {Table::path("yaml_filename", &S::yaml_filename,
                   "the map (Nav2 map_server format: YAML + PGM/PNG image)"),
       Table::value("topic_name", &S::topic_name, "where the map is published (relative: /map)"),
       Table::value("frame_id", &S::frame_id, "frame of the map"),
       Table::path("qos_file", &S::qos_file, "QoS profiles (config/qos/vtt.yaml), \"map\" used")});
  return kTable;
}

}  // namespace

MapServerSettings map_server_settings_from(const config::ParameterSet& p) {
  return table().read(p);
}

std::string map_server_parameters_help() { return table().help(); }

msg::OccupancyGrid map_message(const map_io::MapFile& map, const std::string& frame_id,
                               msg::Time stamp) {
  msg::OccupancyGrid m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id;
  m.info.map_load_time = stamp;
  m.info.resolution = static_cast<float>(map.nominal.resolution);
  m.info.width = static_cast<std::uint32_t>(map.grid.width);
  m.info.height = static_cast<std::uint32_t>(map.grid.height);
  m.info.origin.position = {map.nominal.origin_x, map.nominal.origin_y, 0.0};
  m.info.origin.orientation = node::quaternion_of_yaw(map.nominal.origin_yaw);
  m.data = map.grid.cells;
  return m;
}

int run_map_server(const dds::ParticipantOptions& options, const config::NodeIdentity& identity,
                   const MapServerSettings& settings, const std::atomic<bool>& stop,
                   std::ostream& out) {
  const map_io::MapFile map = map_io::load_map(settings.yaml_filename);
  const dds::QosProfiles qos = dds::load_qos_profiles(settings.qos_file);
  dds::Participant participant(options);
  ros2::NodeGraph graph(participant);
  dds::Writer<msg::OccupancyGrid> writer = participant.create_writer<msg::OccupancyGrid>(
      identity.dds_topic(settings.topic_name), qos.at("map"), {}, dds::TopicNaming::kRaw);
  graph.add(writer);
  writer.write(map_message(map, settings.frame_id, node::time_from_ns(node::wall_clock_ns())));
  out << "map_server: " << identity.resolve_topic(settings.topic_name) << ": " << map.grid.width
      << " x " << map.grid.height << " cells of " << map.nominal.resolution << " m from "
      << settings.yaml_filename << " (DDS " << dds::to_string(participant.vendor()) << ", domain "
      << participant.domain_id() << ")\n";
  while (!stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  out << "map_server: shutting down\n";
  return 0;
}

}  // namespace vtt::map_server_node
