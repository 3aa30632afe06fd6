#pragma once
// A child process of vtt_bench_latency (the tracker, the ping-pong echo, ddsperf, the load):
// spawned with its output in a log file, stopped with SIGINT like ros2 launch does, and read
// for its memory figures from /proc/<pid>/status while it runs.
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace vtt::bench {

class ChildProcess {
 public:
  /// Starts `argv[0]` (a path, or a name looked up in PATH) with `argv`, extra environment
  /// entries "NAME=value" added to this process's environment, stdout (and stderr unless
  /// `share_stderr`) appended to `log_path`. Throws std::runtime_error naming the program when
  /// it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& env,
               std::string log_path, bool share_stderr = false);
  /// Kills (SIGKILL) and reaps the process if it still runs.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& log_path() const { return log_path_; }
  /// True until the process has exited (reaps it when it has).
  bool running();
  /// Sends `signal` (SIGINT, SIGTERM, ...) if it still runs.
  void signal(int signal);
  /// Waits up to `timeout` for the exit; its status (exit code, or 128 + signal), or nullopt.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout);
  /// SIGINT, then SIGKILL after `grace`; the exit status.
  int stop(std::chrono::milliseconds grace);
  /// The last `lines` lines of the log (for error messages).
  std::string log_tail(int lines) const;

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::string log_path_;
};

/// A "VmHWM:" / "VmRSS:" style field of /proc/<pid>/status in kB, or -1 if unreadable
/// (e.g. the process has exited).
long proc_status_kb(pid_t pid, const std::string& field);

/// A fresh file name in the temporary directory: /tmp/vtt_bench_latency.<pid>.<tag>.log.
std::string temp_log_path(const std::string& tag);

}  // namespace vtt::bench
