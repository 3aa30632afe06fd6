#include "config/logger.hpp"

#include <chrono>

namespace vtt::config {
namespace {

// rcutils' colours: DEBUG green, INFO plain, WARN yellow, ERROR and FATAL red.
std::string_view colour_of(LogSeverity severity) {
  switch (severity) {
    case LogSeverity::kDebug:
      return "\033[32m";
    case LogSeverity::kWarn:
      return "\033[33m";
    case LogSeverity::kError:
    case LogSeverity::kFatal:
      return "\033[31m";
    case LogSeverity::kInfo:
      break;
  }
  return "\033[0m";
}
constexpr std::string_view kColourReset = "\033[0m";

std::int64_t wall_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

bool colorize(const char* colorized_env, bool is_terminal) {
  const std::string_view value = colorized_env == nullptr ? "" : colorized_env;
  if (value == "1") return true;
  if (value == "0") return false;
  return is_terminal;
}

}  // namespace

std::string node_logger_name(const NodeIdentity& identity) {
  std::string name;
  for (const char c : identity.name_space()) {
    if (c == '/') {
      if (!name.empty()) name += '.';
    } else {
      name += c;
    }
  }
  if (!name.empty() && name.back() != '.') name += '.';
  return name + identity.name();
}

LogSeverity logger_level(std::string_view name, const RosArguments& args) {
  for (std::string_view scope = name; !scope.empty();) {
    std::optional<LogSeverity> level;
    for (const auto& [rule_name, rule_level] : args.logger_levels) {
      if (rule_name != scope) continue;
      if (const std::optional<LogSeverity> parsed = parse_log_severity(rule_level)) level = parsed;
    }
    if (level) return *level;
    const std::size_t dot = scope.rfind('.');
    scope = dot == std::string_view::npos ? std::string_view() : scope.substr(0, dot);
  }
  if (args.log_level) {
    if (const std::optional<LogSeverity> level = parse_log_severity(*args.log_level)) return *level;
  }
  return LogSeverity::kInfo;
}

LoggerOptions node_logger_options(const NodeIdentity& identity, const RosArguments& args,
                                  const char* format_env, const char* colorized_env,
                                  bool out_is_terminal, bool err_is_terminal) {
  LoggerOptions options;
  options.name = node_logger_name(identity);
  options.level = logger_level(options.name, args);
  if (format_env != nullptr && *format_env != '\0') options.format = format_env;
  options.colorize_out = colorize(colorized_env, out_is_terminal);
  options.colorize_err = colorize(colorized_env, err_is_terminal);
  return options;
}

Logger::Logger(LoggerOptions options, std::ostream& out, std::ostream& err)
    : options_(std::move(options)), out_(out), err_(err) {}

void Logger::log(LogSeverity severity, std::string message) {
  LogRecord record;
  record.severity = severity;
  record.message = std::move(message);
  record.time_ns = wall_clock_ns();
  log(std::move(record));
}

void Logger::log(LogRecord record) {
  if (!enabled(record.severity)) return;
  record.name = options_.name;
  const bool to_err = record.severity >= LogSeverity::kWarn;
  std::string line = format_log_line(options_.format, record);
  if (to_err ? options_.colorize_err : options_.colorize_out) {
    line = std::string(colour_of(record.severity)) + line + std::string(kColourReset);
  }
  const std::lock_guard lock(mutex_);
  (to_err ? err_ : out_) << line << std::endl;  // flushed: a launcher sees each line at once
  if (sink_) sink_(record);
}

void Logger::set_sink(std::function<void(const LogRecord&)> sink) {
  const std::lock_guard lock(mutex_);
  sink_ = std::move(sink);
}

}  // namespace vtt::config
