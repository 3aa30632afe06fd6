#pragma once
/// One log record and the console line rcutils makes of it (RCUTILS_CONSOLE_OUTPUT_FORMAT).
#include <cstdint>
#include <string>
#include <string_view>

#include "config/log_severity.hpp"

namespace vtt::config {

/// What a node logged, where and when: the fields of a console line and of rcl_interfaces/msg/Log.
struct LogRecord {
  LogSeverity severity = LogSeverity::kInfo;
  std::string name;     ///< the logger's name: the node's, "robot1.tracker" in namespace /robot1
  std::string message;  ///< one line, without its newline
  std::string file;     ///< empty when unknown
  std::string function;
  std::uint32_t line = 0;
  std::int64_t time_ns = 0;  ///< wall clock, nanoseconds since the Unix epoch
};

/// rcutils' default console format.
inline constexpr std::string_view kDefaultLogFormat = "[{severity}] [{time}] [{name}]: {message}";

/// `format` with each token replaced as rcutils does: {severity} {name} {message}
/// {function_name} {file_name} {line_number}, {time} (seconds since the epoch with nine digits of
/// nanoseconds, "1700000000.123456789"), {time_as_nanoseconds} ("1700000000123456789") and
/// {date_time_with_ms} (local time, "2023-11-14 22:13:20.123"). Other text, unknown tokens
/// included, is copied as it is.
std::string format_log_line(std::string_view format, const LogRecord& record);

}  // namespace vtt::config
