#pragma once
// A child process (the dds_probe) whose stdout is collected line by line, for the multi-process
// transport tests. Killed with SIGKILL if still running when destroyed.
#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace vtt::test {

class ProbeProcess {
 public:
  /// Starts `program` with `args` (argv[1..]); stderr goes to the test's stderr.
  ProbeProcess(const std::string& program, const std::vector<std::string>& args);
  ~ProbeProcess();
  ProbeProcess(const ProbeProcess&) = delete;
  ProbeProcess& operator=(const ProbeProcess&) = delete;

  /// Waits until a line containing `text` was printed; returns it, or nullopt after `timeout`
  /// or once the process closed its output without printing it.
  std::optional<std::string> wait_for_line(const std::string& text,
                                           std::chrono::milliseconds timeout);
  /// Waits for the exit; returns the exit status (128 + signal for a signal), or nullopt after
  /// `timeout` (the process is then killed).
  std::optional<int> wait_exit(std::chrono::milliseconds timeout);
  void kill_now();   ///< SIGKILL, as a crash would
  void interrupt();  ///< SIGINT, as ros2 launch stops a node
  pid_t pid() const { return pid_; }

  /// All lines printed so far.
  std::vector<std::string> lines() const;
  /// Lines containing every one of `parts`.
  std::vector<std::string> lines_with(const std::vector<std::string>& parts) const;
  /// Everything printed, for failure messages.
  std::string transcript() const;

 private:
  void collect(int fd);

  pid_t pid_ = -1;
  std::optional<int> status_;
  std::thread reader_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::string> lines_;
  bool closed_ = false;  // the child's stdout reached EOF
};

/// The leading "<ms>" of a probe line.
double line_time_ms(const std::string& line);

}  // namespace vtt::test
