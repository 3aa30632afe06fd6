#pragma once
// The command line of vtt_launch.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "launch/supervisor.hpp"

namespace vtt::launch {

/// What the command line asked for.
struct LaunchOptions {
  bool help = false;
  bool dry_run = false;
  std::string launch_file;                           ///< as given
  std::map<std::string, std::string> arg_overrides;  ///< name:=value
  std::vector<std::string> exec_path;                ///< --exec-path, in order
  std::optional<std::string> share_dir;              ///< --share-dir
  std::optional<std::string> log_dir;                ///< --log-dir
  SupervisorOptions supervisor;
};

/// Parses the arguments after argv[0]. Throws LaunchError naming the offending argument.
[[nodiscard]] LaunchOptions parse_launch_options(const std::vector<std::string>& args);

/// The --help text.
[[nodiscard]] std::string launch_usage();

}  // namespace vtt::launch
