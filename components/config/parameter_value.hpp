#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "config/config_error.hpp"
#include "config/config_node.hpp"

namespace vtt::config {

/// A ROS 2 parameter value: the types rcl_interfaces/ParameterValue carries (byte arrays aside).
using ParameterValue =
    std::variant<bool, std::int64_t, double, std::string, std::vector<bool>,
                 std::vector<std::int64_t>, std::vector<double>, std::vector<std::string>>;

/// One parameter of a node, with where it was set.
struct Parameter {
  std::string name;  ///< dotted name: nested maps `a: {b: 1}` give "a.b"
  ParameterValue value;
  SourceLocation where;
  /// Set by a block that can reach nodes of other names (`/**`, `/robot1/*`; not `/**/node`,
  /// which names the node); such parameters are not "unknown" for a node that does not use them.
  bool from_wildcard = false;
};

/// The type as `ros2 param describe` names it: "boolean", "integer", "double", "string",
/// "boolean array", "integer array", "double array", "string array".
std::string type_name(const ParameterValue& value);

/// The value as YAML text, for messages (`2.5`, `"abc"`, `[1, 2]`).
std::string to_text(const ParameterValue& value);

/// Types a YAML value as ROS 2's parameter parser does: quoted scalars are strings; plain ones are
/// boolean, integer, double or string by scalar_text.hpp; a sequence is an array of one type.
/// Two deliberate differences from rcl, both supersets: a sequence mixing integers and doubles is
/// a double array (rcl rejects it), and nothing else changes type silently. Throws ConfigError at
/// the node for null, nested sequences, mappings inside sequences, mixed types and empty
/// sequences (whose element type is unknowable).
ParameterValue parameter_value_from(const ConfigNode& node);

}  // namespace vtt::config
