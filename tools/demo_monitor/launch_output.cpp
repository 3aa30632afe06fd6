#include "demo_monitor/launch_output.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace vtt::demo {

namespace {

constexpr std::array<std::string_view, 3> kLevels = {"INFO", "WARNING", "ERROR"};

/// "[x] rest" -> x and rest; false when the line does not start with a bracketed word.
bool split_bracket(std::string_view line, std::string_view& inside, std::string_view& rest) {
  if (!line.starts_with('[')) return false;
  const std::size_t close = line.find(']');
  if (close == std::string_view::npos || close == 1) return false;
  inside = line.substr(1, close - 1);
  rest = line.substr(close + 1);
  return true;
}

/// A node's log line without rcutils' default prefix: "[ERROR] [1700000000.1] [planner]: no
/// tube" -> "no tube"; any other line as it is.
std::string_view without_log_prefix(std::string_view line) {
  constexpr std::array<std::string_view, 5> kSeverities = {"DEBUG", "INFO", "WARN", "ERROR",
                                                           "FATAL"};
  std::string_view severity;
  std::string_view time;
  std::string_view name;
  std::string_view rest;
  std::string_view after_time;
  if (!split_bracket(line, severity, rest) ||
      std::find(kSeverities.begin(), kSeverities.end(), severity) == kSeverities.end() ||
      !rest.starts_with(' ') || !split_bracket(rest.substr(1), time, after_time) ||
      !after_time.starts_with(' ') || !split_bracket(after_time.substr(1), name, rest) ||
      !rest.starts_with(": ")) {
    return line;
  }
  return rest.substr(2);
}

/// "planner-1" -> "planner": the launcher numbers its processes.
std::string node_of(const std::string& label) {
  std::size_t end = label.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(label[end - 1])) != 0) --end;
  if (end > 0 && end < label.size() && label[end - 1] == '-') return label.substr(0, end - 1);
  return label;
}

}  // namespace

void LaunchOutput::on_line(std::string_view line, bool from_stderr) {
  std::string_view first;
  std::string_view rest;
  if (!split_bracket(line, first, rest)) return;
  for (const std::string_view level : kLevels) {
    std::string_view who;
    std::string_view text;
    if (first == level && rest.starts_with(' ') && split_bracket(rest.substr(1), who, text) &&
        text.starts_with(": ")) {
      on_launcher_message(level, std::string(who), text.substr(2));
      return;
    }
  }
  if (!rest.starts_with(' ')) return;
  (from_stderr ? last_stderr_ : last_stdout_)[std::string(first)] =
      std::string(without_log_prefix(rest.substr(1)));
}

void LaunchOutput::on_launcher_message(std::string_view level, const std::string& who,
                                       std::string_view text) {
  if (level != "ERROR" || who == "launch") return;
  constexpr std::string_view kDied = "process has died [pid ";
  if (!text.starts_with(kDied)) {  // e.g. the executable was not found
    died_.emplace_back(who, "could not be started");
    last_stderr_[who] = std::string(text);
    return;
  }
  // "process has died [pid 42, exit code 1, cmd '...']" -> "exit code 1"
  std::string_view how = text.substr(kDied.size());
  const std::size_t after_pid = how.find(", ");
  how = after_pid == std::string_view::npos ? std::string_view() : how.substr(after_pid + 2);
  how = how.substr(0, how.find(", cmd '"));
  died_.emplace_back(who, std::string(how));
}

std::vector<NodeFailure> LaunchOutput::failures() const {
  std::vector<NodeFailure> out;
  for (const auto& [label, how] : died_) {
    const auto err = last_stderr_.find(label);
    const auto out_line = last_stdout_.find(label);
    const std::string last = err != last_stderr_.end()        ? err->second
                             : out_line != last_stdout_.end() ? out_line->second
                                                              : std::string();
    out.push_back({node_of(label), how, last});
  }
  return out;
}

}  // namespace vtt::demo
