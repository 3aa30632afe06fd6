#include "config/log_format.hpp"

#include <array>
#include <cstdio>
#include <ctime>

namespace vtt::config {
namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;

std::string seconds_text(std::int64_t time_ns) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%lld.%09lld",
                static_cast<long long>(time_ns / kNsPerSecond),
                static_cast<long long>(time_ns % kNsPerSecond));
  return buf.data();
}

std::string date_time_with_ms(std::int64_t time_ns) {
  const std::time_t seconds = static_cast<std::time_t>(time_ns / kNsPerSecond);
  std::tm local{};
  localtime_r(&seconds, &local);
  std::array<char, 32> date{};
  std::strftime(date.data(), date.size(), "%Y-%m-%d %H:%M:%S", &local);
  std::array<char, 40> out{};
  std::snprintf(out.data(), out.size(), "%s.%03lld", date.data(),
                static_cast<long long>(time_ns % kNsPerSecond / 1'000'000));
  return out.data();
}

/// The text of `token` (without braces) for `record`; false when it is not a token rcutils knows.
bool token_text(std::string_view token, const LogRecord& record, std::string& out) {
  if (token == "severity") {
    out = severity_name(record.severity);
  } else if (token == "name") {
    out = record.name;
  } else if (token == "message") {
    out = record.message;
  } else if (token == "function_name") {
    out = record.function;
  } else if (token == "file_name") {
    out = record.file;
  } else if (token == "line_number") {
    out = std::to_string(record.line);
  } else if (token == "time") {
    out = seconds_text(record.time_ns);
  } else if (token == "time_as_nanoseconds") {
    out = std::to_string(record.time_ns);
  } else if (token == "date_time_with_ms") {
    out = date_time_with_ms(record.time_ns);
  } else {
    return false;
  }
  return true;
}

}  // namespace

std::string format_log_line(std::string_view format, const LogRecord& record) {
  std::string line;
  std::size_t at = 0;
  while (at < format.size()) {
    const std::size_t open = format.find('{', at);
    const std::size_t close =
        open == std::string_view::npos ? std::string_view::npos : format.find('}', open);
    if (close == std::string_view::npos) {
      line.append(format.substr(at));
      break;
    }
    line.append(format.substr(at, open - at));
    std::string text;
    if (token_text(format.substr(open + 1, close - open - 1), record, text)) {
      line += text;
      at = close + 1;
    } else {  // not a token: keep the brace and look for one after it
      line += '{';
      at = open + 1;
    }
  }
  return line;
}

}  // namespace vtt::config
