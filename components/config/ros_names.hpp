#pragma once

#include <optional>
#include <string>
#include <string_view>

// ROS 2 name rules (rcl/rmw: validate_node_name, validate_namespace, validate_topic_name,
// expand_topic_name), enough to treat names the way ROS 2 tools will show them.
namespace vtt::config {

/// Why `name` is not a valid node name (letters, digits, '_', not starting with a digit), or
/// nullopt when it is.
std::optional<std::string> node_name_problem(std::string_view name);

/// Why `ns` is not a valid absolute namespace ("/" or "/a/b", tokens like node names), or nullopt.
std::optional<std::string> namespace_problem(std::string_view ns);

/// Why `name` is not a valid topic name before expansion (absolute "/a/b", relative "a/b",
/// private "~" or "~/a", substitutions "{node}", "{ns}", "{namespace}"), or nullopt.
std::optional<std::string> topic_name_problem(std::string_view name);

/// Expands a topic name as rcl_expand_topic_name does: "~" is the node's fully qualified name,
/// a relative name goes under the namespace, {node}/{ns}/{namespace} are substituted. Returns
/// a fully qualified name. Throws std::invalid_argument (with the name and the reason) for an
/// invalid name. Preconditions: `node_name` and `node_namespace` are valid.
std::string expand_topic_name(std::string_view name, std::string_view node_name,
                              std::string_view node_namespace);

/// "/ns/name", or "/name" in the root namespace.
std::string fully_qualified_node_name(std::string_view node_name, std::string_view node_namespace);

}  // namespace vtt::config
