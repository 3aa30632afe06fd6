#pragma once
/// vtt_launch as a child of the demo: in its own process group (so a terminal's Ctrl-C reaches
/// only the demo, which forwards exactly one SIGINT and the launcher shuts down once, cleanly),
/// and sent SIGTERM by the kernel should the demo die (PR_SET_PDEATHSIG).
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace vtt::demo {

class ChildLaunch {
 public:
  /// Starts `exe` with `args` (argv[0] is added). Throws std::runtime_error if fork fails; an
  /// exec failure shows as exit status 127.
  ChildLaunch(const std::string& exe, const std::vector<std::string>& args);
  /// Kills the child (SIGKILL to its group) if it is still running, and reaps it.
  ~ChildLaunch();
  ChildLaunch(const ChildLaunch&) = delete;
  ChildLaunch& operator=(const ChildLaunch&) = delete;

  /// The exit status (code, or 128 + signal) once it has exited; nullopt while it runs.
  std::optional<int> poll();
  /// Sends `signo` to the launcher process only (it signals its nodes itself).
  void signal(int signo) const;
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

}  // namespace vtt::demo
