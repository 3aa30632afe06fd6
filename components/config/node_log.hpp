#pragma once
/// A node process's console log: its Logger (named after the node, levels from `--ros-args
/// --log-level`, format and colours from RCUTILS_CONSOLE_OUTPUT_FORMAT and
/// RCUTILS_COLORIZED_OUTPUT) on std::cout and std::cerr, and the two streams a node writes its
/// lines to: out() logs INFO, err() logs `err_severity` (both honour a leading "warning: ",
/// "error: " or "fatal: ", see classify_log_line).
///
///   config::NodeLog log(command_line->identity, command_line->ros, config::LogSeverity::kWarn);
///   return node.run(stop, log.out(), log.err());
#include <ostream>

#include "config/log_line_stream.hpp"
#include "config/logger.hpp"
#include "config/node_identity.hpp"
#include "config/ros_arguments.hpp"

namespace vtt::config {

class NodeLog {
 public:
  NodeLog(const NodeIdentity& identity, const RosArguments& args, LogSeverity err_severity);

  Logger& logger() { return logger_; }
  std::ostream& out() { return out_; }
  std::ostream& err() { return err_; }

 private:
  Logger logger_;
  LogLineStream out_;
  LogLineStream err_;
};

}  // namespace vtt::config
