#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/argument_error.hpp"
#include "config/parameter_value.hpp"

namespace vtt::config {

/// `-r [node:]from:=to`. `from` "__node"/"__name" renames the node, "__ns" sets its namespace.
struct RemapRule {
  std::string node;  ///< only for the node of this name; empty for every node
  std::string from;
  std::string to;
  std::size_t argument_index = 0;
};

/// `-p [node:]name:=value`, the value typed as a YAML scalar or array by ROS 2's rules.
struct ParameterOverride {
  std::string node;  ///< only for the node of this name (or fully qualified name); empty for all
  Parameter parameter;
};

/// What ROS 2 puts on a node's command line (rcl's argument syntax). ros2 launch starts a node as
/// `exe [args] --ros-args -r __node:=NAME -r __ns:=/NS --params-file F -p k:=v -r from:=to`.
struct RosArguments {
  std::vector<RemapRule> remaps;  ///< in command-line order; the first matching rule wins
  std::vector<std::string> params_files;
  std::vector<ParameterOverride> parameters;
  std::optional<std::string> log_level;  ///< `--log-level LEVEL`, lower-cased
  std::vector<std::pair<std::string, std::string>> logger_levels;  ///< `--log-level NAME:=LEVEL`
  std::optional<std::string> log_config_file;
  std::optional<std::string> enclave;
  /// argv[0] and every argument outside `--ros-args ... [--]`, for the program's own options.
  std::vector<std::string> program_args;
};

/// Parses argv the way rcl does: `--ros-args` starts ROS arguments, `--` ends them, and
/// `--ros-args` may appear again. Inside, accepted: -r/--remap, -p/--param, --params-file,
/// -e/--enclave, --log-level, --log-config-file, --log-file-name, and the
/// --enable-/--disable-{rosout,stdout,external-lib}-logs flags (accepted, ignored).
/// Throws ArgumentError for anything else inside `--ros-args`, a missing value, a rule without
/// ":=", an invalid name, or a -p value that is not a valid parameter value.
RosArguments parse_ros_arguments(const std::vector<std::string>& argv);
RosArguments parse_ros_arguments(int argc, const char* const* argv);

}  // namespace vtt::config
