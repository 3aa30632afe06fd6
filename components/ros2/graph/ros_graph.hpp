#pragma once
/// The ROS 2 view of a DDS graph, by the rules of rmw_dds_common and ros2cli: ROS topics are the
/// DDS topics prefixed "rt/", ROS types are the DDS types "pkg::msg::dds_::T_", nodes are what
/// alive participants list in ros_discovery_info, and an endpoint belongs to the node whose
/// reader or writer GUID list holds it.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "dds/messages/standard.hpp"
#include "dds/transport/dds_graph.hpp"

namespace vtt::ros2 {

/// What rmw reports for an endpoint no node claims.
inline constexpr std::string_view kUnknownNodeName = "_NODE_NAME_UNKNOWN_";
inline constexpr std::string_view kUnknownNodeNamespace = "_NODE_NAMESPACE_UNKNOWN_";

struct RosEndpoint {
  std::string topic;      ///< "/vtt/tube"
  std::string type;       ///< "vtt_msgs/msg/Tube"
  std::string type_hash;  ///< from USER_DATA "typehash=...;", empty when not sent
  bool is_writer = false;
  dds::Guid guid{};
  std::string node_name = std::string(kUnknownNodeName);
  std::string node_namespace = std::string(kUnknownNodeNamespace);
  dds::QosProfile qos;
};

struct RosNode {
  std::string name;
  std::string node_namespace;  ///< "/" or "/robot1"
  std::string enclave;         ///< from the participant's USER_DATA
  std::vector<RosEndpoint> publishers;
  std::vector<RosEndpoint> subscribers;
  /// "/planner", "/robot1/tracker".
  std::string full_name() const;
};

struct RosGraph {
  std::vector<RosNode> nodes;          ///< sorted by full name
  std::vector<RosEndpoint> endpoints;  ///< every ROS topic endpoint
  /// Topic -> its types (more than one is a misconfiguration ROS 2 tools show too), sorted.
  std::map<std::string, std::set<std::string>> topics() const;
  const RosNode* find_node(std::string_view full_name) const;
  std::vector<RosEndpoint> endpoints_on(std::string_view topic) const;
};

/// "rt/vtt/tube" -> "/vtt/tube"; nothing for a DDS topic outside ROS's naming (no "rt/").
std::optional<std::string> dds_topic_to_ros(std::string_view dds_topic);
/// "pkg::msg::dds_::T_" -> "pkg/msg/T"; other DDS types are returned unchanged.
std::string dds_type_to_ros(std::string_view dds_type);
/// A name whose token starts with "_" is hidden (ros2 topic list hides it unless asked).
bool is_hidden_name(std::string_view name);

/// Builds the ROS view; `infos` are the latest ros_discovery_info samples (any order; entries of
/// participants not in `snapshot` are ignored, as rmw drops a participant's info with it).
RosGraph make_ros_graph(const dds::GraphSnapshot& snapshot,
                        const std::vector<msg::ParticipantEntitiesInfo>& infos);

}  // namespace vtt::ros2
