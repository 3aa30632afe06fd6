#pragma once
// The benchmark's time base for intervals: the steady clock in nanoseconds (pose send times,
// answers, the stall probe's wake-ups), never the wall clock the messages carry.
#include <chrono>
#include <cstdint>

namespace vtt::bench {

inline std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace vtt::bench
