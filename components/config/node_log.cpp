#include "config/node_log.hpp"

#include <unistd.h>

#include <cstdlib>
#include <iostream>

namespace vtt::config {

NodeLog::NodeLog(const NodeIdentity& identity, const RosArguments& args, LogSeverity err_severity)
    : logger_(node_logger_options(identity, args, std::getenv("RCUTILS_CONSOLE_OUTPUT_FORMAT"),
                                  std::getenv("RCUTILS_COLORIZED_OUTPUT"),
                                  isatty(STDOUT_FILENO) == 1, isatty(STDERR_FILENO) == 1),
              std::cout, std::cerr),
      out_(logger_, LogSeverity::kInfo),
      err_(logger_, err_severity) {}

}  // namespace vtt::config
