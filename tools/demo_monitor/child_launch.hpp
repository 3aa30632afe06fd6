#pragma once
/// vtt_launch as a child of the demo: in its own process group (so a terminal's Ctrl-C reaches
/// only the demo, which forwards exactly one SIGINT and the launcher shuts down once, cleanly),
/// and sent SIGTERM by the kernel should the demo die (PR_SET_PDEATHSIG). Its stdout and stderr
/// come to the demo through pipes, line by line, so that the demo can both pass them on and read
/// which node failed.
#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "launch/line_buffer.hpp"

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

  /// A whole line of the child's output (without '\n'), and whether it came on stderr.
  using LineSink = std::function<void(std::string_view line, bool from_stderr)>;
  /// Hands every whole line the child has written so far to `sink`, without waiting; once the
  /// child has exited, reads to the end of both pipes (the last line may lack its '\n').
  void read_lines(const LineSink& sink);

 private:
  struct Pipe {
    int fd = -1;
    launch::LineBuffer lines;
  };
  void read_pipe(Pipe& pipe, bool from_stderr, const LineSink& sink);

  pid_t pid_ = -1;
  std::optional<int> status_;
  Pipe out_;
  Pipe err_;
};

}  // namespace vtt::demo
