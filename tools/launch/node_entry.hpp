#pragma once
// One `node:` entry of a launch file, read into a NodeDescription.

#include <optional>
#include <string>
#include <vector>

#include "launch/launch_description.hpp"
#include "launch/value_reader.hpp"

namespace YAML {
class Node;
struct Mark;
}  // namespace YAML

namespace vtt::launch {

/// What the enclosing `group`s and `include`s give every node inside them.
struct NodeScope {
  std::string ros_namespace;  ///< pushed by `push-ros-namespace` (normalized, "" for the root)
  std::vector<EnvVar> env;    ///< `set_env` inside a group or an included file, in order
};

/// Reads the node entry `n` whose key is at `at`; nullopt when its `if:`/`unless:` skips it.
/// A relative `namespace:` goes inside the scope's namespace, as in ROS 2; the scope's
/// environment comes before the node's own `env`. Throws LaunchError ("file:line:column: ...").
[[nodiscard]] std::optional<NodeDescription> read_node_entry(const YAML::Node& n,
                                                             const YAML::Mark& at,
                                                             const ValueReader& r,
                                                             const NodeScope& scope);

}  // namespace vtt::launch
