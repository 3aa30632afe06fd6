#pragma once
// Small Linux process-table queries the supervisor needs to leave nothing behind.

#include <sys/types.h>

#include <vector>

namespace vtt::launch {

/// The pids whose parent is `parent` (read from /proc/<pid>/stat).
[[nodiscard]] std::vector<pid_t> children_of(pid_t parent);

/// True while process group `pgid` has at least one member (zombies included).
[[nodiscard]] bool group_exists(pid_t pgid);

/// "SIGKILL" for 9 and so on (strsignal's names are prose, ROS 2 prints these).
[[nodiscard]] const char* signal_name(int signo);

}  // namespace vtt::launch
