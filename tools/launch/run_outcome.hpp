#pragma once
// The launcher's exit status rule (bringup/README.md, "Exit status"), kept apart from the
// process handling so it can be tested on its own.

#include <string>
#include <vector>

namespace vtt::launch {

/// Why the launch ended; the first reason recorded wins.
enum class EndReason { kNone, kTriggerExited, kSignal, kTimeout, kAllExited, kStartFailure };

/// Collects what happened during a launch and turns it into an exit status:
/// - a node with on_exit: shutdown ended the launch: its status (exit code, or 128 + signal)
///   if non-zero; else 1 if another node failed or a shutdown needed escalation; else 0;
/// - the launcher got SIGINT/SIGTERM/SIGHUP: 128 + that signal;
/// - --timeout expired: 124 (as timeout(1));
/// - every node exited by itself: 1 if one failed or a shutdown needed escalation, else 0;
/// - a node could not be started: 1.
/// A node "failed" if it exited non-zero or was killed by a signal before the shutdown began
/// and was not restarted by respawn; a death that respawn recovers from is reported, not failed.
class RunOutcome {
 public:
  /// `wait_status` as returned by waitpid. Call for deaths before the shutdown began.
  void node_died(const std::string& label, int wait_status, bool will_respawn);
  void trigger_exited(const std::string& label, int wait_status);
  void launcher_signal(int signo);
  void timed_out();
  void all_exited();
  void start_failed(const std::string& label);
  /// The node did not exit within the SIGINT timeout and got `signo` (SIGTERM or SIGKILL).
  void escalated(const std::string& label, int signo);

  [[nodiscard]] EndReason reason() const { return reason_; }
  [[nodiscard]] int exit_status() const;
  /// One sentence for the final log line, e.g. "planner-1 (on_exit: shutdown) exited with 0".
  [[nodiscard]] std::string explanation() const;

 private:
  void end(EndReason r);

  EndReason reason_ = EndReason::kNone;
  std::string trigger_label_;
  int trigger_status_ = 0;  ///< exit code or 128 + signal
  int signal_ = 0;
  std::vector<std::string> failures_;
  std::vector<std::string> escalations_;
};

/// Exit code for a waitpid status: WEXITSTATUS, or 128 + the signal, as shells do.
[[nodiscard]] int status_code(int wait_status);
/// "exit code 3" or "killed by SIGKILL".
[[nodiscard]] std::string describe_status(int wait_status);

}  // namespace vtt::launch
