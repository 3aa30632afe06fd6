#include "tools/dds_probe/probe_log.hpp"

#include <cstdio>

namespace vtt::probe {

double ProbeLog::elapsed_ms() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
      .count();
}

void ProbeLog::line(const std::string& text) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::printf("%.1f %s\n", elapsed_ms(), text.c_str());
  std::fflush(stdout);
}

}  // namespace vtt::probe
