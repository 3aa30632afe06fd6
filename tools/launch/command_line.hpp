#pragma once
// Turns a node description into the argv and environment of its process, the way ROS 2's
// launch does: node args, then `--ros-args -r __node:=N -r __ns:=/NS --params-file F
// -p k:=v -r from:=to`.

#include <string>
#include <vector>

#include "launch/launch_description.hpp"

namespace vtt::launch {

/// Everything needed to start (and to print) one node process.
struct ChildCommand {
  std::string label;              ///< "planner-1": output prefix and log file name
  std::vector<std::string> argv;  ///< argv[0] is the executable (or the launch prefix)
  std::vector<EnvVar> env;        ///< set on top of the launcher's environment, in order
};

/// Builds the command of `node`, the `index`-th (1-based) node of the launch, whose executable
/// was resolved to `exec_path`. `global_env` are the launch's `set_env` entries.
[[nodiscard]] ChildCommand build_command(const NodeDescription& node, int index,
                                         const std::string& exec_path,
                                         const std::vector<EnvVar>& global_env);

/// `s` quoted for a POSIX shell when it needs it (for --dry-run and messages).
[[nodiscard]] std::string shell_quote(const std::string& s);

/// "VAR=value ... argv..." with shell quoting: a line one can paste into a shell.
[[nodiscard]] std::string format_command(const ChildCommand& cmd);

}  // namespace vtt::launch
