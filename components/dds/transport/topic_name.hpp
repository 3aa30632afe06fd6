#pragma once
/// ROS 2 topic naming on raw DDS: a ROS name "/vtt/tube" is the DDS topic "rt/vtt/tube".
/// The name rules and expansion are vtt::config's (rcl's rules), shared with parameters.
#include <string>
#include <string_view>

namespace vtt::dds {

/// Expands a ROS topic name for a node as rcl does ("/a/b" absolute, "a/b" under the namespace,
/// "~/a" under the node, {node}/{ns} substitutions) and prefixes "rt": the DDS topic name that
/// ROS 2 tools show as the expanded name. Throws std::invalid_argument naming the bad name.
std::string ros_topic_to_dds(std::string_view name, std::string_view node_name,
                             std::string_view node_namespace);

/// Validates and normalises a node namespace: "" -> "/", "robot1" -> "/robot1".
/// Throws std::invalid_argument naming it when invalid.
std::string normalize_namespace(std::string_view node_namespace);

/// Throws std::invalid_argument naming it when `name` is not a valid ROS node name.
void check_node_name(std::string_view name);

}  // namespace vtt::dds
