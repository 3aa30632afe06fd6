#pragma once
// Starting one node process: its own process group, stdin from /dev/null, stdout and stderr
// into pipes the supervisor polls, the launcher's environment plus the node's variables.

#include <sys/types.h>

#include "launch/command_line.hpp"
#include "launch/unique_fd.hpp"

namespace vtt::launch {

/// A started process: its pid (also its process group id) and the read ends of its output.
struct SpawnedProcess {
  pid_t pid = -1;
  UniqueFd out;  ///< non-blocking, close-on-exec
  UniqueFd err;  ///< non-blocking, close-on-exec
};

/// Starts `cmd` with fork/exec. The child gets default signal dispositions and an empty
/// signal mask, its own process group (so a terminal's Ctrl-C reaches only the launcher,
/// which then shuts the children down in order) and SIGTERM should the launcher die.
/// Throws LaunchError when the process cannot be created or its executable not run (the exec
/// error is reported through a close-on-exec pipe, so this is known before returning).
[[nodiscard]] SpawnedProcess spawn_process(const ChildCommand& cmd);

}  // namespace vtt::launch
