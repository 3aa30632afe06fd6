#include "config/log_severity.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace vtt::config {
namespace {

constexpr std::array<std::pair<LogSeverity, std::string_view>, 5> kNames = {{
    {LogSeverity::kDebug, "DEBUG"},
    {LogSeverity::kInfo, "INFO"},
    {LogSeverity::kWarn, "WARN"},
    {LogSeverity::kError, "ERROR"},
    {LogSeverity::kFatal, "FATAL"},
}};

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  return std::ranges::equal(
      a, b, [](unsigned char x, unsigned char y) { return std::toupper(x) == std::toupper(y); });
}

}  // namespace

std::string_view severity_name(LogSeverity severity) {
  for (const auto& [s, name] : kNames) {
    if (s == severity) return name;
  }
  return "UNKNOWN";
}

std::optional<LogSeverity> parse_log_severity(std::string_view level) {
  for (const auto& [s, name] : kNames) {
    if (equal_ignoring_case(level, name)) return s;
  }
  return std::nullopt;
}

}  // namespace vtt::config
