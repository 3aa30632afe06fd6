#pragma once
/// vtt_map_server's logic: the map file (Nav2 map_server format, map_io/map_file.hpp) as the
/// nav_msgs/OccupancyGrid that nav2_map_server publishes, on /map, reliable and transient local.
#include <atomic>
#include <iosfwd>
#include <string>

#include "config/node_identity.hpp"
#include "config/parameter_set.hpp"
#include "dds/messages/standard.hpp"
#include "dds/transport/participant.hpp"
#include "map_io/map_file.hpp"

namespace vtt::map_server_node {

/// Parameters, with nav2_map_server's names where it has them (yaml_filename, topic_name,
/// frame_id).
struct MapServerSettings {
  std::string yaml_filename;  ///< required: the map's YAML (image next to it)
  std::string topic_name = "map";
  std::string frame_id = "map";
  std::string qos_file;  ///< required: QoS profiles, "map" among them
};

MapServerSettings map_server_settings_from(const config::ParameterSet& parameters);
std::string map_server_parameters_help();

/// The message nav2_map_server would publish for `map`: resolution as float32 and origin as the
/// YAML's nearest doubles, the grid's cells (row 0 at the bottom), stamped `stamp`.
msg::OccupancyGrid map_message(const map_io::MapFile& map, const std::string& frame_id,
                               msg::Time stamp);

/// Loads the map (errors at the YAML's line), publishes it once, then stays alive until `stop`
/// (the map is transient local: the writer must live for late joiners). Returns 0.
int run_map_server(const dds::ParticipantOptions& participant, const config::NodeIdentity& identity,
                   const MapServerSettings& settings, const std::atomic<bool>& stop,
                   std::ostream& out);

}  // namespace vtt::map_server_node
