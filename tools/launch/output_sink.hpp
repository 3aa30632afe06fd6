#pragma once
// Where children's lines and the launcher's own messages go: prefixed on the terminal, and/or
// into per-process files in the log folder.

#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "launch/launch_description.hpp"

namespace vtt::launch {

/// Which stream of a child a line came from.
enum class Stream { kStdout, kStderr };

/// Writes whole lines. Screen lines are collected and written with one write(2) per flush() (or
/// per 64 KiB), always ending at a line end, so lines never tear; launcher messages flush first
/// so that the order of events is kept.
class OutputSink {
 public:
  /// `log_dir` is created the first time a line must go to a file.
  explicit OutputSink(std::string log_dir);
  ~OutputSink();
  OutputSink(const OutputSink&) = delete;
  OutputSink& operator=(const OutputSink&) = delete;

  /// A line of process `label` (e.g. "planner-1"): "[planner-1] text" on the launcher's stdout
  /// or stderr, and/or into "<log_dir>/planner-1-stdout.log" (or -stderr.log).
  void child_line(const std::string& label, Stream stream, OutputMode mode, std::string_view text);
  /// Writes the screen lines collected so far.
  void flush();

  /// A launcher message in ROS 2's form "[LEVEL] [who]: text" on stderr (and launch.log
  /// once the log folder exists).
  void info(const std::string& who, const std::string& text);
  void warn(const std::string& who, const std::string& text);
  void error(const std::string& who, const std::string& text);

  [[nodiscard]] const std::string& log_dir() const { return log_dir_; }

 private:
  void message(const char* level, const std::string& who, const std::string& text);
  std::ofstream* log_file(const std::string& name);

  std::string pending_out_;  ///< whole screen lines not yet written to stdout
  std::string pending_err_;  ///< and to stderr
  std::string log_dir_;
  bool log_dir_ready_ = false;
  bool log_dir_failed_ = false;
  std::map<std::string, std::unique_ptr<std::ofstream>> files_;
};

/// Writes all of `data` to `fd`, retrying on EINTR and short writes; gives up silently when the
/// reader is gone (EPIPE), because a launcher must not die of a closed terminal.
void write_all(int fd, std::string_view data);

}  // namespace vtt::launch
