#pragma once
// Runs vtt_launch as a real process for a test and collects its stdout and stderr.

#include <sys/types.h>

#include <string>
#include <vector>

namespace vtt::launch::testing {

/// One vtt_launch process in its own process group. The destructor kills it if still running.
class LauncherProcess {
 public:
  /// Starts `exe` with `args` (argv[0] is added).
  LauncherProcess(const std::string& exe, const std::vector<std::string>& args);
  ~LauncherProcess();
  LauncherProcess(const LauncherProcess&) = delete;
  LauncherProcess& operator=(const LauncherProcess&) = delete;

  /// Reads output until stdout or stderr contains `text` `count` times; false on timeout.
  bool wait_for(const std::string& text, double timeout_s, int count = 1);
  /// Sends `signo` to the launcher only (not to its children).
  void signal(int signo) const;
  /// Waits for the exit and returns its status (exit code, or 128 + signal); on timeout kills
  /// the launcher and returns -1.
  int wait(double timeout_s);

  [[nodiscard]] const std::string& out() const { return out_; }
  [[nodiscard]] const std::string& err() const { return err_; }
  [[nodiscard]] pid_t pid() const { return pid_; }

 private:
  /// Reads what is available within `timeout_ms`; false when both pipes are closed.
  bool pump(int timeout_ms);

  pid_t pid_ = -1;
  int out_fd_ = -1;
  int err_fd_ = -1;
  std::string out_;
  std::string err_;
  bool exited_ = false;
  int status_ = -1;
};

/// Number of non-overlapping occurrences of `needle` in `hay`.
[[nodiscard]] int count_of(const std::string& hay, const std::string& needle);

/// True while a process with that pid exists (zombies included).
[[nodiscard]] bool process_exists(pid_t pid);

/// The pid the launcher reported for `label` ("[INFO] [label]: process started with pid [N]"),
/// the `nth` time (1-based); -1 if not found.
[[nodiscard]] pid_t started_pid(const std::string& launcher_err, const std::string& label,
                                int nth = 1);

}  // namespace vtt::launch::testing
