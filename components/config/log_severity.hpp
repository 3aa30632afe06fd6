#pragma once
/// The five severities of a ROS 2 log record, with rcutils' numbers (also the `level` values of
/// rcl_interfaces/msg/Log) and names.
#include <cstdint>
#include <optional>
#include <string_view>

namespace vtt::config {

enum class LogSeverity : std::uint8_t {
  kDebug = 10,
  kInfo = 20,
  kWarn = 30,
  kError = 40,
  kFatal = 50,
};

/// "DEBUG", "INFO", "WARN", "ERROR" or "FATAL", as rcutils prints {severity}.
std::string_view severity_name(LogSeverity severity);

/// The severity a `--log-level` value names ("debug" ... "fatal", any case); nullopt for "unset"
/// (the logger keeps the level it would have without the rule) and for anything else.
std::optional<LogSeverity> parse_log_severity(std::string_view level);

}  // namespace vtt::config
