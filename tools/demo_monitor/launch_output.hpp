#pragma once
/// What the demo learns from vtt_launch's output: the last line each node wrote, and which node
/// died how. Node lines are "[planner-1] text" (the launcher's prefix; a node's text is a log
/// line "[ERROR] [time] [planner]: message", of which the message is kept); the launcher's own
/// messages are "[LEVEL] [who]: text", among them "[ERROR] [planner-1]: process has died [pid
/// 42, exit code 1, cmd '...']" and, for a node that could not be started, "[ERROR]
/// [planner-1]: <why>" (tools/launch/supervisor.cpp).
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "demo_monitor/run_summary.hpp"

namespace vtt::demo {

class LaunchOutput {
 public:
  /// One whole line (without '\n') of the launcher's stdout or stderr.
  void on_line(std::string_view line, bool from_stderr);

  /// The nodes that died, in the order they died: the node name (the label without its "-N"),
  /// how, and the last line it wrote (its stderr if it wrote any there, else its stdout).
  [[nodiscard]] std::vector<NodeFailure> failures() const;

 private:
  void on_launcher_message(std::string_view level, const std::string& who, std::string_view text);

  std::map<std::string, std::string> last_stderr_;  ///< label -> line
  std::map<std::string, std::string> last_stdout_;
  std::vector<std::pair<std::string, std::string>> died_;  ///< (label, how)
};

}  // namespace vtt::demo
