#pragma once
/// Thread-safe line output of dds_probe: "<ms since start> <text>", flushed per line so that a
/// test reading the pipe sees events as they happen.
#include <chrono>
#include <mutex>
#include <string>

namespace vtt::probe {

class ProbeLog {
 public:
  void line(const std::string& text);
  /// Milliseconds since this log was created (steady clock).
  double elapsed_ms() const;

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
};

}  // namespace vtt::probe
