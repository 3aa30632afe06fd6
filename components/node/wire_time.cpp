#include "node/wire_time.hpp"

#include <chrono>
#include <cmath>

namespace vtt::node {

namespace {
constexpr std::int64_t kNsPerSecond = 1'000'000'000;
}  // namespace

std::int64_t to_ns(const msg::Time& t) {
  return static_cast<std::int64_t>(t.sec) * kNsPerSecond + static_cast<std::int64_t>(t.nanosec);
}

std::int64_t to_ns(const msg::Duration& d) {
  return static_cast<std::int64_t>(d.sec) * kNsPerSecond + static_cast<std::int64_t>(d.nanosec);
}

msg::Time time_from_ns(std::int64_t ns) {
  return {static_cast<std::int32_t>(ns / kNsPerSecond),
          static_cast<std::uint32_t>(ns % kNsPerSecond)};
}

msg::Duration duration_from_ns(std::int64_t ns) {
  return {static_cast<std::int32_t>(ns / kNsPerSecond),
          static_cast<std::uint32_t>(ns % kNsPerSecond)};
}

std::int64_t seconds_to_ns(double s) { return std::llround(s * 1e9); }

std::int64_t wall_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace vtt::node
