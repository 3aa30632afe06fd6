#include "launch/output_sink.hpp"

#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <system_error>

namespace vtt::launch {

void write_all(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      return;
    }
    data.remove_prefix(static_cast<size_t>(n));
  }
}

OutputSink::OutputSink(std::string log_dir) : log_dir_(std::move(log_dir)) {}

OutputSink::~OutputSink() { flush(); }

void OutputSink::flush() {
  write_all(STDOUT_FILENO, pending_out_);
  pending_out_.clear();
  write_all(STDERR_FILENO, pending_err_);
  pending_err_.clear();
}

void OutputSink::child_line(const std::string& label, Stream stream, OutputMode mode,
                            std::string_view text) {
  if (mode == OutputMode::kScreen || mode == OutputMode::kBoth) {
    constexpr size_t kBatch = size_t{64} * 1024;
    std::string& pending = stream == Stream::kStdout ? pending_out_ : pending_err_;
    pending.append("[").append(label).append("] ").append(text).append("\n");
    if (pending.size() >= kBatch) {
      flush();
    }
  }
  if (mode == OutputMode::kLog || mode == OutputMode::kBoth) {
    const char* suffix = stream == Stream::kStdout ? "-stdout.log" : "-stderr.log";
    if (std::ofstream* f = log_file(label + suffix)) {
      *f << text << '\n';
      f->flush();
    }
  }
}

void OutputSink::info(const std::string& who, const std::string& text) {
  message("INFO", who, text);
}

void OutputSink::warn(const std::string& who, const std::string& text) {
  message("WARNING", who, text);
}

void OutputSink::error(const std::string& who, const std::string& text) {
  message("ERROR", who, text);
}

void OutputSink::message(const char* level, const std::string& who, const std::string& text) {
  flush();
  const std::string line = std::string("[") + level + "] [" + who + "]: " + text + "\n";
  write_all(STDERR_FILENO, line);
  if (log_dir_ready_) {
    if (std::ofstream* f = log_file("launch.log")) {
      *f << line;
      f->flush();
    }
  }
}

std::ofstream* OutputSink::log_file(const std::string& name) {
  if (log_dir_failed_) {
    return nullptr;
  }
  if (!log_dir_ready_) {
    std::error_code ec;
    std::filesystem::create_directories(log_dir_, ec);
    if (ec) {
      log_dir_failed_ = true;
      message("ERROR", "launch",
              "cannot create log folder " + log_dir_ + ": " + ec.message() +
                  "; output: log lines are dropped");
      return nullptr;
    }
    log_dir_ready_ = true;
    message("INFO", "launch", "All log files can be found below " + log_dir_);
  }
  auto& slot = files_[name];
  if (!slot) {
    slot = std::make_unique<std::ofstream>(std::filesystem::path(log_dir_) / name, std::ios::app);
  }
  return slot->good() ? slot.get() : nullptr;
}

}  // namespace vtt::launch
