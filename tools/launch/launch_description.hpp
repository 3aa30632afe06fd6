#pragma once
// The resolved content of a launch file: every substitution already applied, every value
// checked. The supervisor and the command-line builder work only on these plain structs.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vtt::launch {

/// Where a node's stdout/stderr lines go (ROS 2's `output`).
enum class OutputMode {
  kScreen,  ///< prefixed lines on the launcher's stdout/stderr
  kLog,     ///< only into files in the log folder
  kBoth,    ///< both
};

/// One `-p name:=value` parameter; `value` is already in ROS 2 command-line syntax.
struct InlineParam {
  std::string name;
  std::string value;
};

/// One `-r from:=to` remapping.
struct Remap {
  std::string from;
  std::string to;
};

/// One environment variable set for a child (or for all children with `set_env`).
struct EnvVar {
  std::string name;
  std::string value;
};

/// Where in which file an entry was written, so that runtime messages can point at it.
struct SourceLocation {
  std::string file;
  int line = 0;  ///< 1-based
};

/// A `node` entry of the launch file.
struct NodeDescription {
  std::string exec;                        ///< executable name or path
  std::string pkg;                         ///< informational only
  std::string name;                        ///< ROS node name (`__node`), may be empty
  std::string ros_namespace;               ///< absolute (starts with '/'), may be empty
  std::vector<std::string> args;           ///< extra arguments before `--ros-args`
  std::vector<std::string> param_files;    ///< `--params-file` in order
  std::vector<InlineParam> params;         ///< `-p` in order
  std::vector<Remap> remaps;               ///< `-r` in order
  std::vector<EnvVar> env;                 ///< set for this node only, after `set_env`
  std::vector<std::string> launch_prefix;  ///< words put before the executable (e.g. gdb)
  std::vector<std::string> ros_args;       ///< extra words inside `--ros-args`
  std::optional<std::string> dds;          ///< "fastdds" or "cyclonedds" (vtt extension)
  bool respawn = false;
  double respawn_delay_s = 0.0;  ///< seconds between death and restart
  int respawn_max_retries = -1;  ///< -1: unlimited (ROS 2 default)
  OutputMode output = OutputMode::kScreen;
  bool on_exit_shutdown = false;  ///< the launch ends when this node exits
  SourceLocation where;
};

/// The whole launch: global environment and the nodes in start order.
struct LaunchDescription {
  std::string file;                         ///< the launch file as given
  std::map<std::string, std::string> args;  ///< resolved `arg` values, for --dry-run
  std::vector<EnvVar> env;                  ///< `set_env` entries in order
  std::vector<NodeDescription> nodes;
};

}  // namespace vtt::launch
