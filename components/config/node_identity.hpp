#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "config/ros_arguments.hpp"

namespace vtt::config {

/// A node's name, namespace and topic remaps after ROS 2 arguments, resolved as rcl does, so
/// `ros2 node list` and `ros2 topic list` would show what this says.
class NodeIdentity {
 public:
  /// `default_name` is the name the code gives the node ("planner"); `default_namespace` is
  /// usually "/". `-r [name:]__node:=X` and `-r [name:]__ns:=/Y` override them (first matching
  /// rule wins; as in rcl, the prefix of a __node rule refers to the default name, that of a
  /// __ns rule to the name after the __node rules). Topic remaps apply in order; those with a
  /// node prefix only when it equals the node's final name. Throws ArgumentError for a
  /// remap that cannot be expanded for this node, std::invalid_argument for invalid defaults.
  NodeIdentity(std::string default_name, std::string default_namespace, const RosArguments& args);

  const std::string& name() const { return name_; }
  const std::string& name_space() const { return namespace_; }
  /// "/ns/name" ("/name" in the root namespace).
  std::string fully_qualified_name() const;

  /// The fully qualified topic name that `name` refers to for this node, as rcl_node_resolve_name:
  /// expanded ("tube" in /robot1 -> "/robot1/tube", "~/debug" -> "/robot1/planner/debug",
  /// "/diagnostics" stays), then remapped by the first rule whose `from`, expanded for this
  /// node, equals it (so `-r tube:=x` and `-r /robot1/tube:=x` are the same rule in /robot1).
  /// Throws std::invalid_argument for an invalid name.
  std::string resolve_topic(std::string_view name) const;

  /// The DDS topic name ROS 2 uses for `name`: "rt" + resolve_topic(name).
  std::string dds_topic(std::string_view name) const;

 private:
  struct ExpandedRemap {
    std::string from;  ///< fully qualified
    std::string to;    ///< fully qualified
  };

  std::string name_;
  std::string namespace_;
  std::vector<ExpandedRemap> remaps_;
};

}  // namespace vtt::config
