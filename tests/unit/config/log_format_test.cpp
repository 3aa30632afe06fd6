// The console line of a log record, as rcutils formats it, and the severity names and levels.
#include "config/log_format.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <ctime>

#include "config/log_severity.hpp"

namespace vtt::config {
namespace {

LogRecord sample_record() {
  LogRecord r;
  r.severity = LogSeverity::kWarn;
  r.name = "robot1.tracker";
  r.message = "pose deadline missed";
  r.file = "tracker_node.cpp";
  r.function = "run";
  r.line = 161;
  r.time_ns = 1'700'000'000'012'345'678;
  return r;
}

TEST(LogFormat, DefaultFormatIsRcutilsWithSecondsAndNineDigitsOfNanoseconds) {
  EXPECT_EQ(format_log_line(kDefaultLogFormat, sample_record()),
            "[WARN] [1700000000.012345678] [robot1.tracker]: pose deadline missed");
}

TEST(LogFormat, EveryTokenIsReplaced) {
  EXPECT_EQ(format_log_line("{severity}|{name}|{message}|{function_name}|{file_name}|"
                            "{line_number}|{time}|{time_as_nanoseconds}",
                            sample_record()),
            "WARN|robot1.tracker|pose deadline missed|run|tracker_node.cpp|161|"
            "1700000000.012345678|1700000000012345678");
}

TEST(LogFormat, DateTimeWithMillisecondsIsLocalTime) {
  ::setenv("TZ", "UTC", 1);
  ::tzset();
  EXPECT_EQ(format_log_line("{date_time_with_ms}", sample_record()), "2023-11-14 22:13:20.012");
}

TEST(LogFormat, UnknownTokensAndLoneBracesAreCopied) {
  EXPECT_EQ(format_log_line("{nope} {severity} { {message", sample_record()),
            "{nope} WARN { {message");
  EXPECT_EQ(format_log_line("no tokens", sample_record()), "no tokens");
  EXPECT_EQ(format_log_line("{{name}}", sample_record()), "{robot1.tracker}");
}

TEST(LogSeverityNames, AsRcutilsPrintsThemWithRosLogLevels) {
  EXPECT_EQ(severity_name(LogSeverity::kDebug), "DEBUG");
  EXPECT_EQ(severity_name(LogSeverity::kInfo), "INFO");
  EXPECT_EQ(severity_name(LogSeverity::kWarn), "WARN");
  EXPECT_EQ(severity_name(LogSeverity::kError), "ERROR");
  EXPECT_EQ(severity_name(LogSeverity::kFatal), "FATAL");
  // rcl_interfaces/msg/Log levels
  EXPECT_EQ(static_cast<int>(LogSeverity::kDebug), 10);
  EXPECT_EQ(static_cast<int>(LogSeverity::kFatal), 50);
}

TEST(LogSeverityNames, ParsedInAnyCaseUnsetAndOthersAreNone) {
  EXPECT_EQ(parse_log_severity("debug"), LogSeverity::kDebug);
  EXPECT_EQ(parse_log_severity("Warn"), LogSeverity::kWarn);
  EXPECT_EQ(parse_log_severity("FATAL"), LogSeverity::kFatal);
  EXPECT_FALSE(parse_log_severity("unset"));
  EXPECT_FALSE(parse_log_severity("warning"));
  EXPECT_FALSE(parse_log_severity(""));
}

}  // namespace
}  // namespace vtt::config
