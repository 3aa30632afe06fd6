#pragma once
/// A node's logger, as rcutils' console output handler behaves: records below the logger's level
/// are dropped; the others are formatted by RCUTILS_CONSOLE_OUTPUT_FORMAT (default
/// "[{severity}] [{time}] [{name}]: {message}"), DEBUG and INFO to the out stream, WARN, ERROR
/// and FATAL to the err stream, each line coloured by severity when asked.
///
///   Logger log(node_logger_options(identity, args, std::getenv(...), ...), std::cout, std::cerr);
///   log.log(LogSeverity::kWarn, "pose deadline missed");
///   // [WARN] [1700000000.123456789] [tracker]: pose deadline missed
#include <functional>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config/log_format.hpp"
#include "config/log_severity.hpp"
#include "config/node_identity.hpp"
#include "config/ros_arguments.hpp"

namespace vtt::config {

struct LoggerOptions {
  std::string name;
  LogSeverity level = LogSeverity::kInfo;  ///< records below it are dropped
  std::string format = std::string(kDefaultLogFormat);
  bool colorize_out = false;  ///< colour the lines of the out stream (DEBUG, INFO)
  bool colorize_err = false;  ///< colour the lines of the err stream (WARN and above)
};

/// ROS 2's logger name for a node: its namespace and name joined by dots, without the leading
/// slash ("tracker" in /, "robot1.tracker" in /robot1).
std::string node_logger_name(const NodeIdentity& identity);

/// The level of logger `name` after `--log-level` rules, as rcutils resolves it: the rule of
/// the name itself or of its nearest dotted ancestor ("robot1" for "robot1.tracker"; the last
/// rule of a name wins), else `--log-level LEVEL`, else INFO. "unset" rules are skipped.
LogSeverity logger_level(std::string_view name, const RosArguments& args);

/// What the environment asks of the console: `format_env` is RCUTILS_CONSOLE_OUTPUT_FORMAT (null
/// or empty: the default), `colorized_env` RCUTILS_COLORIZED_OUTPUT ("1" colours, "0" does not,
/// null or anything else: colour only a stream that is a terminal, `out_is_terminal` and
/// `err_is_terminal`).
LoggerOptions node_logger_options(const NodeIdentity& identity, const RosArguments& args,
                                  const char* format_env, const char* colorized_env,
                                  bool out_is_terminal, bool err_is_terminal);

class Logger {
 public:
  /// Writes to `out` and `err`, which must outlive the logger.
  Logger(LoggerOptions options, std::ostream& out, std::ostream& err);

  const std::string& name() const { return options_.name; }
  bool enabled(LogSeverity severity) const { return severity >= options_.level; }

  /// Prints `message` as one record of `severity`, now, if enabled. Thread-safe.
  void log(LogSeverity severity, std::string message);
  /// Prints `record` (its name replaced by the logger's) if enabled. Thread-safe.
  void log(LogRecord record);

  /// Passes every record printed from now on to `sink` too, right after printing it and under
  /// the same lock (so records reach it one at a time, in order): how a node's log reaches
  /// /rosout. An empty function removes the sink. Thread-safe.
  void set_sink(std::function<void(const LogRecord&)> sink);

 private:
  LoggerOptions options_;
  std::ostream& out_;
  std::ostream& err_;
  std::mutex mutex_;  // one line at a time on each stream; guards sink_
  std::function<void(const LogRecord&)> sink_;
};

}  // namespace vtt::config
