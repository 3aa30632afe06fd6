#pragma once
/// The map server's topics (names as node/topics.hpp says, shown for the default namespace).
///  - /map   nav_msgs/OccupancyGrid (QoS "map": reliable, transient local, depth 1, as
///           nav2_map_server publishes it), the map file's grid in frame_id; published once at
///           start, so a late subscriber still gets it
#include <string_view>

namespace vtt::map_server_node {

/// Relative, as nav2_map_server's topic_name "map": /map, or /robot1/map in a namespace.
inline constexpr std::string_view kMapTopic = "map";

}  // namespace vtt::map_server_node
