#pragma once
/// Where vtt's shipped files (config/, bringup/) are for the running program: an installed
/// program at <prefix>/bin finds them in <prefix>/share/vtt (what `$(find-pkg-share vtt)` names);
/// a program in a build tree finds them in the source tree it was configured from.
#include <optional>
#include <string>

namespace vtt::config {

/// <prefix> when the running executable is <prefix>/bin/<program> of an installed vtt (with
/// <prefix>/share/vtt/config); none in a build tree.
std::optional<std::string> install_prefix();

/// <prefix>/share/vtt of an install, else the source tree.
std::string share_dir();

/// The shipped parameter file of node `node` ("planner" -> <share>/config/planner.yaml).
std::string shipped_parameter_file(const std::string& node);

}  // namespace vtt::config
