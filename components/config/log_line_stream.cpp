#include "config/log_line_stream.hpp"

#include <array>

namespace vtt::config {
namespace {

struct SeverityWord {
  std::string_view word;
  LogSeverity severity;
};
constexpr std::array<SeverityWord, 3> kSeverityWords = {{
    {"warning: ", LogSeverity::kWarn},
    {"error: ", LogSeverity::kError},
    {"fatal: ", LogSeverity::kFatal},
}};

}  // namespace

LogRecord classify_log_line(std::string_view line, LogSeverity fallback) {
  LogRecord record;
  record.severity = fallback;
  for (const SeverityWord& w : kSeverityWords) {
    if (line.starts_with(w.word)) {
      record.severity = w.severity;
      line.remove_prefix(w.word.size());
      break;
    }
  }
  record.message = std::string(line);
  return record;
}

LogLineStream::LogLineStream(Logger& logger, LogSeverity fallback)
    : std::ostream(nullptr), buffer_(logger, fallback) {
  rdbuf(&buffer_);
}

LogLineStream::~LogLineStream() { buffer_.flush_pending(); }

void LogLineStream::LineBuffer::flush_pending() {
  if (!pending_.empty()) log_pending();
}

void LogLineStream::LineBuffer::log_pending() {
  const LogRecord classified = classify_log_line(pending_, fallback_);
  pending_.clear();
  logger_.log(classified.severity, classified.message);
}

LogLineStream::LineBuffer::int_type LogLineStream::LineBuffer::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  if (ch == '\n') {
    log_pending();
  } else {
    pending_ += ch;
  }
  return c;
}

std::streamsize LogLineStream::LineBuffer::xsputn(const char* s, std::streamsize n) {
  for (std::streamsize i = 0; i < n; ++i) overflow(traits_type::to_int_type(s[i]));
  return n;
}

}  // namespace vtt::config
