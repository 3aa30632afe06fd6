// A node's logger: its name and level from the command line, the streams and colours of each
// severity, and the stream that turns a node's lines into records.
#include "config/logger.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "config/log_line_stream.hpp"

namespace vtt::config {
namespace {

RosArguments ros_args(const std::vector<std::string>& ros) {
  std::vector<std::string> argv = {"vtt_tracker", "--ros-args"};
  argv.insert(argv.end(), ros.begin(), ros.end());
  return parse_ros_arguments(argv);
}

// Lines of `text` with the "[{time}] " part removed (it changes with every run).
std::vector<std::string> lines_without_time(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t open = line.find("] [");
    const std::size_t close = line.find("] [", open + 1);
    if (open != std::string::npos && close != std::string::npos) {
      line.erase(open + 1, close - open);
    }
    lines.push_back(line);
  }
  return lines;
}

struct Console {
  std::ostringstream out;
  std::ostringstream err;
};

LoggerOptions options(const std::string& name, LogSeverity level) {
  LoggerOptions o;
  o.name = name;
  o.level = level;
  return o;
}

TEST(NodeLoggerName, IsTheNamespaceAndNameJoinedByDots) {
  EXPECT_EQ(node_logger_name(NodeIdentity("tracker", "/", ros_args({}))), "tracker");
  EXPECT_EQ(node_logger_name(NodeIdentity("tracker", "/", ros_args({"-r", "__ns:=/robot1"}))),
            "robot1.tracker");
  EXPECT_EQ(node_logger_name(NodeIdentity("plant", "/a/b", ros_args({"-r", "__node:=p2"}))),
            "a.b.p2");
}

TEST(LoggerLevel, FromTheRulesOfTheNameItsAncestorsThenTheDefault) {
  EXPECT_EQ(logger_level("tracker", ros_args({})), LogSeverity::kInfo);
  EXPECT_EQ(logger_level("tracker", ros_args({"--log-level", "debug"})), LogSeverity::kDebug);
  const RosArguments named =
      ros_args({"--log-level", "error", "--log-level", "tracker:=warn", "--log-level",
                "robot1:=debug", "--log-level", "tracker:=fatal", "--log-level", "plant:=unset"});
  EXPECT_EQ(logger_level("tracker", named), LogSeverity::kFatal);  // the last rule wins
  EXPECT_EQ(logger_level("robot1.tracker", named), LogSeverity::kDebug);
  EXPECT_EQ(logger_level("plant", named), LogSeverity::kError);  // unset: the default
  EXPECT_EQ(logger_level("planner", named), LogSeverity::kError);
}

TEST(Logger, InfoAndDebugGoToOutWarnAndAboveToErrInTheDefaultFormat) {
  Console c;
  Logger log(options("tracker", LogSeverity::kDebug), c.out, c.err);
  log.log(LogSeverity::kDebug, "d");
  log.log(LogSeverity::kInfo, "tracker ready: x");
  log.log(LogSeverity::kWarn, "w");
  log.log(LogSeverity::kError, "e");
  log.log(LogSeverity::kFatal, "f");
  EXPECT_EQ(
      lines_without_time(c.out.str()),
      (std::vector<std::string>{"[DEBUG] [tracker]: d", "[INFO] [tracker]: tracker ready: x"}));
  EXPECT_EQ(lines_without_time(c.err.str()),
            (std::vector<std::string>{"[WARN] [tracker]: w", "[ERROR] [tracker]: e",
                                      "[FATAL] [tracker]: f"}));
  EXPECT_NE(c.out.str().find("] [1"), std::string::npos) << c.out.str();  // seconds since 1970
}

TEST(Logger, DropsRecordsBelowItsLevel) {
  Console c;
  Logger log(options("plant", LogSeverity::kWarn), c.out, c.err);
  EXPECT_FALSE(log.enabled(LogSeverity::kInfo));
  EXPECT_TRUE(log.enabled(LogSeverity::kWarn));
  log.log(LogSeverity::kDebug, "d");
  log.log(LogSeverity::kInfo, "i");
  log.log(LogSeverity::kError, "e");
  EXPECT_EQ(c.out.str(), "");
  EXPECT_EQ(lines_without_time(c.err.str()), std::vector<std::string>{"[ERROR] [plant]: e"});
}

TEST(Logger, TheEnvironmentSetsFormatAndColours) {
  const RosArguments args = ros_args({"--log-level", "debug"});
  const NodeIdentity planner("planner", "/", args);
  const LoggerOptions plain = node_logger_options(planner, args, nullptr, nullptr, false, false);
  EXPECT_EQ(plain.name, "planner");
  EXPECT_EQ(plain.level, LogSeverity::kDebug);
  EXPECT_EQ(plain.format, kDefaultLogFormat);
  EXPECT_FALSE(plain.colorize_out || plain.colorize_err);
  const LoggerOptions tty = node_logger_options(planner, args, "", nullptr, false, true);
  EXPECT_EQ(tty.format, kDefaultLogFormat);
  EXPECT_FALSE(tty.colorize_out);
  EXPECT_TRUE(tty.colorize_err);  // colour only on a terminal by default
  EXPECT_FALSE(node_logger_options(planner, args, nullptr, "0", true, true).colorize_out);
  EXPECT_TRUE(node_logger_options(planner, args, nullptr, "1", false, false).colorize_err);

  Console c;
  Logger log(node_logger_options(planner, args, "{name} {severity}: {message}", "1", false, false),
             c.out, c.err);
  log.log(LogSeverity::kInfo, "i");
  log.log(LogSeverity::kWarn, "w");
  log.log(LogSeverity::kDebug, "d");
  EXPECT_EQ(c.out.str(), "\033[0mplanner INFO: i\033[0m\n\033[32mplanner DEBUG: d\033[0m\n");
  EXPECT_EQ(c.err.str(), "\033[33mplanner WARN: w\033[0m\n");
}

TEST(LogLineStream, EachLineIsOneRecordItsSeverityWordDecides) {
  EXPECT_EQ(classify_log_line("warning: pose deadline missed", LogSeverity::kInfo).severity,
            LogSeverity::kWarn);
  EXPECT_EQ(classify_log_line("warning: pose deadline missed", LogSeverity::kInfo).message,
            "pose deadline missed");
  EXPECT_EQ(classify_log_line("error: no pose", LogSeverity::kWarn).severity, LogSeverity::kError);
  EXPECT_EQ(classify_log_line("fatal: x", LogSeverity::kWarn).severity, LogSeverity::kFatal);
  const LogRecord plain = classify_log_line("planner: no tube: error: x", LogSeverity::kError);
  EXPECT_EQ(plain.severity, LogSeverity::kError);
  EXPECT_EQ(plain.message, "planner: no tube: error: x");

  Console c;
  Logger log(options("tracker", LogSeverity::kInfo), c.out, c.err);
  {
    LogLineStream out(log, LogSeverity::kInfo);
    LogLineStream err(log, LogSeverity::kWarn);
    out << "tracker ready: " << 3 << " boxes\n"
        << "max_run_time_s reached" << std::endl;
    err << "stopped: silent\nerror: no pose" << std::endl;
    out << "\n"
        << "unterminated";
    EXPECT_EQ(lines_without_time(c.out.str()).size(), 3U);  // the last waits for its newline
  }
  EXPECT_EQ(lines_without_time(c.out.str()),
            (std::vector<std::string>{"[INFO] [tracker]: tracker ready: 3 boxes",
                                      "[INFO] [tracker]: max_run_time_s reached",
                                      "[INFO] [tracker]: ", "[INFO] [tracker]: unterminated"}));
  EXPECT_EQ(lines_without_time(c.err.str()),
            (std::vector<std::string>{"[WARN] [tracker]: stopped: silent",
                                      "[ERROR] [tracker]: no pose"}));
}

}  // namespace
}  // namespace vtt::config
