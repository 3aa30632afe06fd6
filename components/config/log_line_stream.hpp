#pragma once
/// An std::ostream whose every line becomes one record of a Logger: what lets a node that writes
/// its lines to `out` and `err` streams log as a ROS 2 node without knowing about the logger.
///
///   LogLineStream warnings(logger, LogSeverity::kWarn);
///   warnings << "tracker silent for 0.3 s\n";   // [WARN] [...] [tracker]: tracker silent ...
///   warnings << "error: tube lost" << std::endl; // [ERROR] [...] [tracker]: tube lost
#include <ostream>
#include <streambuf>
#include <string>

#include "config/logger.hpp"

namespace vtt::config {

/// The severity a line says it has, and its text without that word: "warning: x" is WARN "x",
/// "error: x" ERROR "x", "fatal: x" FATAL "x"; any other line is `fallback` and kept whole.
LogRecord classify_log_line(std::string_view line, LogSeverity fallback);

/// Not thread-safe (one writer at a time, as for any std::ostream); the Logger it feeds is.
class LogLineStream : public std::ostream {
 public:
  /// `logger` must outlive the stream. A line without a severity word is `fallback`.
  LogLineStream(Logger& logger, LogSeverity fallback);
  ~LogLineStream() override;
  LogLineStream(const LogLineStream&) = delete;
  LogLineStream& operator=(const LogLineStream&) = delete;

 private:
  class LineBuffer : public std::streambuf {
   public:
    LineBuffer(Logger& logger, LogSeverity fallback) : logger_(logger), fallback_(fallback) {}
    /// Logs what is pending as a last line (text written without a final newline).
    void flush_pending();

   protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* s, std::streamsize n) override;

   private:
    void log_pending();  // logs pending_ as one line, even an empty one, and clears it

    Logger& logger_;
    LogSeverity fallback_;
    std::string pending_;  // the line being written, without its newline
  };
  LineBuffer buffer_;
};

}  // namespace vtt::config
